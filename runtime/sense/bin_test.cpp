// An open-top bin, bin(x, y, z, wall), in isolation: what is put in rests on its floor between its
// walls and reads In; what stands beside it does not; the realizer puts things inside.
#include <doctest/doctest.h>

#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

// The storage bin (examples/storage.btg) on a table: 7.5 × 30 × 7 cm, walls and floor 1.2 cm.
const char* kBench = R"(domain bins;
import "std/household.btg";

scene bench {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.0m, 4cm) at (0.5, 0, -0.02);
  object crate: bin = bin(7.5cm, 30cm, 7cm, 1.2cm) at (0.45, 0, 0.035) mass 2kg;
  object a: block = box(2.4cm, 2.4cm, 2.4cm) at (0.3, 0.3, 0.012) mass 0.05kg;
  object b: block = box(2.4cm, 2.4cm, 2.4cm) at (0.3, -0.3, 0.012) mass 0.05kg;
}

tasks Bins in bench {
  init: HandEmpty(panda), On(a, table), On(b, table), On(crate, table);
  task t: goal In(a, crate);
}
)";

constexpr double kFloorTop = 0.012;  // the bin's floor is 1.2 cm thick, standing on z = 0

struct Bench {
  Example example{"bins.btg", kBench};
  PredicateSensor sensor{*example.domain, *example.set};
  std::unique_ptr<sim::World> world = example.world();
  sim::BodyIndex crate = example.body("crate"), a = example.body("a"), b = example.body("b");
  bool operator()(const std::string& literal) const {
    const model::GroundLiteral lit = example.literal(literal);
    std::optional<bool> value = sensor.holds(*world, lit.predicate, lit.args);
    REQUIRE_MESSAGE(value, literal);
    return *value;
  }
  void drop(sim::BodyIndex x, const Eigen::Vector3d& at) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = at;
    world->setObjectPose(x, pose);
  }
};

TEST_CASE("a lego dropped into the bin lands on its floor and reads In; one beside it does not") {
  Bench s;
  s.world->settle(0.3);
  CHECK(s("On(crate, table)"));
  // a falls from 2 cm above the rim towards one end; b stands on the table against a long wall.
  s.drop(s.a, {0.45, 0.08, 0.07 + 0.02 + 0.012});
  s.drop(s.b, {0.45 + 0.0375 + 0.015, 0, 0.012});
  s.world->settle(1.5);
  const Eigen::Vector3d pa = s.world->pose(s.a).translation();
  CHECK(pa.z() == doctest::Approx(kFloorTop + 0.012).epsilon(0.05));  // on the floor, not sunk
  CHECK(std::abs(pa.x() - 0.45) < 0.0255 - 0.012);                    // between the long walls
  CHECK(s("In(a, crate)"));
  CHECK_FALSE(s("On(a, table)"));  // the floor lifts it more than the 1 cm support gap
  CHECK_FALSE(s("On(a, crate)"));  // inside, not on the rim
  CHECK_FALSE(s("In(b, crate)"));
  CHECK(s("On(b, table)"));
  CHECK(s("On(crate, table)"));
  // Held, a is in the hand, not in the bin.
  s.world->placeInHand(s.example.body("panda"), s.a);
  CHECK_FALSE(s("In(a, crate)"));
}

TEST_CASE("the realizer puts legos inside the bin at free spots, and out of it") {
  Bench s;
  RealizeResult r = realizeState(*s.world, s.sensor,
                                 {s.example.literal("In(a, crate)"), s.example.literal("In(b, crate)"),
                                  s.example.literal("On(crate, table)")},
                                 {});
  for (const std::string& p : r.problems) MESSAGE(p);
  CHECK(r.ok);
  CHECK(s("In(a, crate)"));
  CHECK(s("In(b, crate)"));
  CHECK((s.world->pose(s.a).translation() - s.world->pose(s.b).translation()).norm() > 0.024);
  r = realizeState(*s.world, s.sensor, {s.example.literal("not In(a, crate)")}, {});
  for (const std::string& p : r.problems) MESSAGE(p);
  CHECK(r.ok);
  CHECK_FALSE(s("In(a, crate)"));
  CHECK(s("In(b, crate)"));
}

}  // namespace
}  // namespace btgc::sense
