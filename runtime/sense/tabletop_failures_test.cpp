// Two tabletop failures that the refinement experiment relies on, happening physically (issue 5):
// a block stacked onto a block that is not clear does not end up On it, and an object put from a
// plate onto the table is no longer On the plate. The actions run their policy templates on the
// simulated Panda (a one-action tree each), and the outcome is sensed from physics.
#include <doctest/doctest.h>

#include "runtime/sense/realize.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

const char* kTable = R"(domain tabletop_failures;
import "std/manipulation.btg";

action Pick(r: arm, x: movable, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x);
  add: Holding(r, x), Clear(s);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}

// Stack's model asks Clear(s); these tests run it without that precondition guarding it.
action Stack(r: arm, x: movable, s: movable) {
  pre: Holding(r, x), Clear(s);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x), Clear(s);
  policy: place_on;
}

action PutDown(r: arm, x: movable, s: place) {
  pre: Holding(r, x);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x);
  policy: place_on;
}

scene table_top {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.15, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, 0.05, 0.02) mass 0.1kg;
  object c: block = box(4cm, 4cm, 4cm) at (0.45, 0.15, 0.02) mass 0.1kg;
  object plate: movable = box(16cm, 16cm, 1.5cm) at (0.4, -0.3, 0.0075) mass 0.3kg;
}

tasks Table in table_top {
  init: HandEmpty(panda), On(a, table), On(b, table), On(c, table), On(plate, table),
        Clear(a), Clear(b), Clear(c), Clear(plate);
  task t: goal On(a, b);
}
)";

struct Table {
  Example example{"tabletop_failures.btg", kTable};
  PredicateSensor sensor{*example.domain, *example.set};
  std::unique_ptr<sim::World> world = example.world();

  bool operator()(const std::string& literal) const {
    const model::GroundLiteral lit = example.literal(literal);
    return sensor.holds(*world, lit.predicate, lit.args).value_or(false);
  }
  void setUp(const std::vector<std::string>& texts) {
    std::vector<model::GroundLiteral> literals;
    for (const std::string& t : texts) literals.push_back(example.literal(t));
    const RealizeResult r = realizeState(*world, sensor, literals);
    for (const std::string& p : r.problems) MESSAGE(p);
    REQUIRE(r.ok);
  }
  std::vector<ExecutionRecord> run(const std::vector<std::string>& actions) {
    return testing::runActions(example, *world, sensor, actions);
  }
};

TEST_CASE("stacking onto a block that is not clear does not give On(x, y)") {
  Table t;
  t.setUp({"Holding(panda, a)", "On(c, b)", "On(b, table)"});
  REQUIRE(t("On(c, b)"));
  REQUIRE_FALSE(t("Clear(b)"));
  const std::vector<ExecutionRecord> runs = t.run({"Stack(panda, a, b)"});
  // a is lowered towards b's top, where c stands: a meets c and the arm cannot go on; the stack
  // fails with a still in the hand, and a is not On b.
  REQUIRE(runs.size() == 1);
  CHECK(runs[0].status == bt::NodeStatus::Failure);
  CHECK(t("Holding(panda, a)"));
  CHECK_FALSE(t("On(a, b)"));
  const double a_bottom = t.world->pose(t.example.body("a")).translation().z() - 0.02;
  CHECK(a_bottom > 0.04 + 0.02);  // above b's top by more than half of c
}

TEST_CASE("putting an object from a plate onto the table leaves On(x, plate) false") {
  Table t;
  t.setUp({"On(a, plate)", "On(plate, table)"});
  REQUIRE(t("On(a, plate)"));
  const std::vector<ExecutionRecord> runs = t.run({"Pick(panda, a, plate)", "PutDown(panda, a, table)"});
  REQUIRE(runs.size() == 2);
  CHECK(runs[1].status == bt::NodeStatus::Success);
  CHECK_FALSE(t("On(a, plate)"));
  CHECK(t("On(a, table)"));
  CHECK(t("Clear(plate)"));
}

}  // namespace
}  // namespace btgc::sense
