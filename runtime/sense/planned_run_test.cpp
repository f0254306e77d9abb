// The planner's trees run against the simulated Panda: the six goals of examples/blocks.btg and
// examples/cover.btg, and a planned run that recovers from a disturbance.
#include <doctest/doctest.h>

#include <algorithm>

#include "compiler/plan/plan.h"
#include "runtime/bt/bt.h"
#include "runtime/sense/physical_backend.h"
#include "runtime/sense/realize.h"
#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

struct PlannedRun {
  bt::RunResult result;
  std::string unmet;  // goal literals that do not read true at the end
  std::size_t executions = 0;
};

PlannedRun runPlanned(const Example& e, const std::string& task_name,
                      std::function<void(sim::World&, PhysicalBackend&)> disturb = {},
                      std::function<void(sim::World&)> prepare = {}) {
  const model::Domain& domain = *e.domain;
  const auto set_index = static_cast<std::uint32_t>(e.set - domain.task_sets.data());
  std::uint32_t task = 0;
  while (domain.nameOf(e.set->tasks.at(task).name) != task_name) ++task;
  plan::PlanOptions options;
  options.tasks = {task};
  const plan::PlanResult planned = plan::Plan(domain, set_index, options);
  REQUIRE(planned.tasks.at(0).tree);

  std::unique_ptr<sim::World> world = e.world();
  if (prepare) prepare(*world);
  PredicateSensor sensor(domain, *e.set);
  PhysicalBackend backend(*world, sensor);
  if (disturb) {
    backend.setDisturbance([&](sim::World& w, double) { disturb(w, backend); });
  }
  bt::Tree tree(planned.tasks[0].tree->root, {&domain, e.set});
  bt::RunOptions run_options;
  run_options.max_time = 120;
  PlannedRun out;
  out.result = bt::run(tree, backend, run_options);
  for (const model::GroundLiteral& goal : e.set->tasks[task].goal) {
    if (sensor.holds(*world, goal.predicate, goal.args) != std::optional<bool>(!goal.negated)) {
      out.unmet += domain.toString(goal, *e.set) + " ";
    }
  }
  out.executions = backend.executions().size();
  for (const ExecutionRecord& r : backend.executions()) {
    if (r.status == bt::NodeStatus::Failure) MESSAGE(r.action << " failed: " << r.reason);
  }
  return out;
}

TEST_CASE("every goal of Blocks and Cover runs to success in simulation") {
  for (const char* file : {"blocks.btg", "cover.btg"}) {
    Example e(file);
    for (const model::Task& task : e.set->tasks) {
      const std::string name = e.domain->nameOf(task.name);
      CAPTURE(file);
      CAPTURE(name);
      const PlannedRun run = runPlanned(e, name);
      CHECK(run.result.status == bt::NodeStatus::Success);
      CHECK(run.unmet == "");
    }
  }
}

// Storage: a lego each into the bin (one arm each), the bin onto the board (two arms together).
TEST_CASE("every goal of Storage runs to success in simulation") {
  Example storage("storage.btg");
  for (const model::Task& task : storage.set->tasks) {
    const std::string name = storage.domain->nameOf(task.name);
    CAPTURE(name);
    const PlannedRun run = runPlanned(storage, name);
    CHECK(run.result.status == bt::NodeStatus::Success);
    CHECK(run.unmet == "");
    MESSAGE("Storage." << name << ": " << run.result.time << " s simulated");
  }
}

// Tidy Home: the Fetch drives between the tables, the wall cabinet and the fridge, opens and
// closes doors and puts things away (68-82 s simulated for easy and hard).
TEST_CASE("every goal of Tidy Home runs to success in simulation") {
  Example home("tidy_home.btg");
  for (const model::Task& task : home.set->tasks) {
    const std::string name = home.domain->nameOf(task.name);
    CAPTURE(name);
    const PlannedRun run = runPlanned(home, name);
    CHECK(run.result.status == bt::NodeStatus::Success);
    CHECK(run.unmet == "");
    MESSAGE("TidyHome." << name << ": " << run.result.time << " s simulated");
  }
}

// Cook Meal: the Fetch drives between the tables, the oven, the microwave, the lamp and the
// radio, puts food into the appliances, switches them on and serves the pie (83-117 s simulated;
// easy ends 2.8 s inside runPlanned's 120 s limit).
TEST_CASE("every goal of Cook Meal runs to success in simulation") {
  Example kitchen("cook_meal.btg");
  for (const model::Task& task : kitchen.set->tasks) {
    const std::string name = kitchen.domain->nameOf(task.name);
    CAPTURE(name);
    const PlannedRun run = runPlanned(kitchen, name);
    CHECK(run.result.status == bt::NodeStatus::Success);
    CHECK(run.unmet == "");
    MESSAGE("CookMeal." << name << ": " << run.result.time << " s simulated");
  }
}

TEST_CASE("a lego inside the bin rides along when two arms carry the bin onto the board") {
  Example storage("storage.btg");
  const sim::BodyIndex lego = storage.body("left_lego"), bin = storage.body("center_big_box");
  PredicateSensor probe(*storage.domain, *storage.set);
  const model::GroundLiteral in_bin = storage.literal("In(left_lego, center_big_box)");
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
  double highest = 0;
  bool always_inside = true;
  const PlannedRun run = runPlanned(
      storage, "hard",
      [&](sim::World& w, PhysicalBackend&) {
        always_inside = always_inside && probe.holds(w, in_bin.predicate, in_bin.args).value_or(false);
        end = w.pose(lego).translation();
        highest = std::max(highest, end.z());
      },
      [&](sim::World& w) {
        const RealizeResult r = realizeState(w, probe, {in_bin});
        REQUIRE(r.ok);
        start = w.pose(lego).translation();
        CHECK(w.pose(bin).translation().x() == doctest::Approx(0.3));
      });
  CHECK(run.result.status == bt::NodeStatus::Success);
  CHECK(run.unmet == "");
  CHECK(always_inside);
  // The bin went 20 cm along x onto the 2 cm board, lifted clear of it on the way; the lego with it.
  CHECK(end.x() - start.x() == doctest::Approx(0.2).epsilon(0.05));
  CHECK(end.z() - start.z() == doctest::Approx(0.02).epsilon(0.15));
  CHECK(highest > start.z() + 0.05);
}

TEST_CASE("a planned run recovers when a block it has stacked is knocked back to the table") {
  Example blocks("blocks.btg");
  // medium: On(c, b), On(b, a). Once b stands on a and the arm goes for c, b is put back
  // on the table: On(b, a) fails, and the tree must stack b again before it can finish.
  bool knocked = false;
  const sim::BodyIndex a = blocks.body("a"), b = blocks.body("b");
  PredicateSensor probe(*blocks.domain, *blocks.set);
  const model::GroundLiteral b_on_a = blocks.literal("On(b, a)");
  const PlannedRun run = runPlanned(blocks, "medium", [&](sim::World& w, PhysicalBackend&) {
    if (knocked || !probe.holds(w, b_on_a.predicate, b_on_a.args).value_or(false)) return;
    if (w.heldObject(blocks.body("panda"))) return;  // wait until the hand is free again
    Eigen::Isometry3d spot = Eigen::Isometry3d::Identity();
    spot.translation() = w.pose(a).translation() + Eigen::Vector3d(0.1, -0.2, 0);
    w.setObjectPose(b, spot);
    knocked = true;
  });
  CHECK(knocked);
  CHECK(run.result.status == bt::NodeStatus::Success);
  CHECK(run.unmet == "");
  CHECK(run.executions > 4);  // more than the four actions of the undisturbed plan
}

}  // namespace
}  // namespace btgc::sense
