// An open-top bin, bin(x, y, z, wall), in isolation: what is put in rests on its floor between its
// walls and reads In; what stands beside it does not; the realizer puts things inside.
#include <doctest/doctest.h>

#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

// The storage bin's shape (examples/storage.btg) on a table: 7.5 × 30 × 7 cm, walls and floor
// 1.2 cm (lighter here: these tests are about what is inside).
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

// The Storage bin (examples/storage.btg: 10 kg) where the left Panda of that scene reaches it.
const char* kOneArm = R"(domain one_arm;
import "std/household.btg";

// Grip the bin's middle across its width and lift it 10 cm.
policy solo_lift(r: arm, x: movable) {
  open(r);
  reach(r, above(x.grasp, 10cm), 90deg);
  reach(r, x.grasp, 90deg);
  close(r);
  lift(r, 10cm);
}

action LiftAlone(r: arm, x: bin, s: surface) {
  pre: HandEmpty(r), On(x, s);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: solo_lift;
}

scene storage_left {
  robot left_franka: arm = urdf("robots/panda.urdf") at (0, 0.5, 0);
  fixture center_table: place = box(50cm, 60cm, 4cm) at (0.4, 0, -0.02);
  object center_big_box: bin = bin(7.5cm, 30cm, 7cm, 1.2cm) at (0.3, 0, 0.035) mass 10kg;
}

tasks OneArm in storage_left {
  init: HandEmpty(left_franka), On(center_big_box, center_table);
  task t: goal Holding(left_franka, center_big_box);
}
)";

TEST_CASE("one arm alone cannot lift the 10 kg Storage bin: the lift stalls") {
  Example e("one_arm.btg", kOneArm);
  PredicateSensor sensor(*e.domain, *e.set);
  std::unique_ptr<sim::World> world = e.world();
  const sim::BodyIndex bin = e.body("center_big_box");
  const std::vector<ExecutionRecord> runs =
      testing::runActions(e, *world, sensor, {"LiftAlone(left_franka, center_big_box, center_table)"});
  // The grasp engages, but the lift stalls at the torque limits with the bin barely off the
  // table (two arms carry it onto the board: planned_run_test.cpp).
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].status == bt::NodeStatus::Failure);
  CHECK(runs[0].reason.find("lift") != std::string::npos);
  CHECK(world->pose(bin).translation().z() - 0.035 < 0.03);
}

}  // namespace
}  // namespace btgc::sense
