#include "runtime/arm/policy_runner.h"

#include <doctest/doctest.h>

#include "compiler/check/check.h"
#include "runtime/arm/keypoints.h"
#include "runtime/arm/motion_primitives.h"

namespace btgc::arm {
namespace {

// Two blocks on the blocks.btg table, with the std vocabulary and policy templates.
const char* kSource = R"(domain arm_policies;
import "std/manipulation.btg";

// Deliberately out of reach: 1.5 m above the block.
policy reach_far(r: arm, x: movable) {
  reach(r, above(x.top, 1.5m), 0deg);
}

// A primitive the standard registry does not know (as issue 5's will be, until registered).
primitive nudge(r: arm, d: length);
policy nudge_up(r: arm) {
  nudge(r, 2cm);
}

scene table_top {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.1, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, 0.1, 0.02) mass 0.1kg;
}
)";

// The checked domain of kSource and a world built from its scene.
struct Fixture {
  SourceMap sources;
  DiagnosticSink diagnostics;
  std::shared_ptr<const model::Domain> domain;
  const model::Scene* scene = nullptr;
  std::unique_ptr<sim::World> world;
  sim::BodyIndex panda = 0, table = 0, a = 0, b = 0;

  Fixture() {
    RealFileSystem real;
    OverlayFileSystem fs(&real);
    fs.set("/virtual/arm_policies.btg", kSource);
    CheckOptions options;
    options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
    domain = Check("/virtual/arm_policies.btg", fs, sources, options, diagnostics).domain;
    for (const Diagnostic& d : diagnostics.diagnostics()) MESSAGE(d.message);
    REQUIRE(domain);
    scene = &domain->scenes.at(0);
    sim::RobotModels robots = sim::loadSceneRobots(*scene, fs, sources, diagnostics);
    world = sim::World::build(*domain, *scene, robots, diagnostics);
    REQUIRE(world);
    panda = *world->findBody("panda");
    table = *world->findBody("table");
    a = *world->findBody("a");
    b = *world->findBody("b");
  }
  const model::PolicyTemplate& policy(const char* name) const {
    return domain->policies.at(*domain->findPolicy(name));
  }
  PolicyRunner runner(const char* name, std::vector<sim::BodyIndex> objects,
                      std::vector<double> hyperparameters = {},
                      const ArmOptions& options = {}) const {
    return PolicyRunner(*domain, *scene, policy(name),
                        PolicyBinding{std::move(objects), std::move(hyperparameters)},
                        standardPrimitives(), options);
  }
};

TEST_CASE("top_grasp then place_on stacks one block on the other (poses from the world)") {
  Fixture f;
  PolicyRunner grasp = f.runner("top_grasp", {f.panda, f.a});
  const PolicyReport& picked = grasp.runToCompletion(*f.world);
  INFO(describe(picked));
  REQUIRE(picked.status == StepStatus::Success);
  CHECK(f.world->heldObject(f.panda) == f.a);
  CHECK(f.world->pose(f.a).translation().z() > 0.1);  // lifted by `approach` = 10 cm

  PolicyRunner place = f.runner("place_on", {f.panda, f.a, f.b});
  const PolicyReport& placed = place.runToCompletion(*f.world);
  INFO(describe(placed));
  REQUIRE(placed.status == StepStatus::Success);
  f.world->settle(1.0);

  // Sensed, not assumed: a is free, sits 4 cm above b's centre, centred on it, at rest, and
  // pushes on b.
  CHECK_FALSE(f.world->heldObject(f.panda));
  const Eigen::Vector3d pa = f.world->pose(f.a).translation();
  const Eigen::Vector3d pb = f.world->pose(f.b).translation();
  CHECK((pa - pb).head<2>().norm() < 0.01);
  CHECK(pa.z() - pb.z() == doctest::Approx(0.04).epsilon(0.05));
  CHECK(f.world->velocity(f.a).linear.norm() < 1e-3);
  bool on_b = false;
  for (const sim::Contact& c : f.world->contacts(f.a))
    if (c.other == f.b && c.normal_force > 0.5) on_b = true;
  CHECK(on_b);
  // b has not moved from its place on the table.
  CHECK((pb - Eigen::Vector3d(0.45, 0.1, 0.02)).norm() < 0.005);
}

TEST_CASE("the report names each step as run, with its TCP-to-target errors") {
  Fixture f;
  PolicyRunner grasp = f.runner("top_grasp", {f.panda, f.a});
  const PolicyReport& r = grasp.runToCompletion(*f.world);
  REQUIRE(r.status == StepStatus::Success);
  REQUIRE(r.steps.size() == 5);
  CHECK(r.steps[0].call == "open(panda)");
  CHECK(r.steps[1].call == "reach(panda, above(a.grasp, approach=0.1 m), yaw=0 deg)");
  CHECK(r.steps[3].outcome.reason == "holding 'a'");
  for (int i : {1, 2, 4}) {
    CHECK(r.steps[i].outcome.has_target);
    CHECK(r.steps[i].outcome.position_error < 0.005);
    CHECK(r.steps[i].outcome.orientation_error < 0.05);
  }
  // Steps run back to back, in world time.
  for (std::size_t i = 1; i < r.steps.size(); ++i)
    CHECK(r.steps[i].start_time >= r.steps[i - 1].start_time);
  CHECK(r.end_time > r.start_time);
}

TEST_CASE("a step's keypoints are read from the world when the step starts") {
  Fixture f;
  PolicyRunner grasp = f.runner("top_grasp", {f.panda, f.a});
  grasp.start(*f.world);
  const double dt = grasp.options().control_period;
  // While the hand approaches above a (step 2), a is moved 3 cm; the descent (step 3) follows.
  while (grasp.status() == StepStatus::Running && grasp.report().steps.size() < 2) {
    f.world->advance(dt);
    grasp.tick(*f.world, dt);
  }
  REQUIRE(grasp.report().steps.size() == 2);
  Eigen::Isometry3d moved = f.world->pose(f.a);
  moved.translation().y() += 0.03;
  f.world->setObjectPose(f.a, moved);
  const PolicyReport& r = grasp.runToCompletion(*f.world);
  INFO(describe(r));
  REQUIRE(r.status == StepStatus::Success);
  CHECK(f.world->heldObject(f.panda) == f.a);
  CHECK(r.steps[2].outcome.target.y() == doctest::Approx(moved.translation().y()).epsilon(1e-3));
}

// The guard against a trial the physics crawls through (one took 642 s of wall time for 7.5 s
// of world time): counted in integrator steps per second of world time, so the cut comes at the
// same world time on every machine.
TEST_CASE("a policy the integrator crawls through fails as stalled, at the same point each run") {
  Fixture plain;
  PolicyRunner plain_grasp = plain.runner("top_grasp", {plain.panda, plain.a});
  const PolicyReport& normal = plain_grasp.runToCompletion(*plain.world);
  REQUIRE(normal.status == StepStatus::Success);
  CHECK(normal.integrator_attempts > 0);
  CHECK(normal.peak_integrator_rate > 0);
  // The default limit leaves an ordinary grasp far below it.
  CHECK(normal.peak_integrator_rate * 4 < ArmOptions{}.max_integrator_rate);

  ArmOptions strict;
  strict.max_integrator_rate = normal.peak_integrator_rate / 2;
  std::vector<double> cut_times;
  for (int run = 0; run < 2; ++run) {
    Fixture f;
    PolicyRunner grasp = f.runner("top_grasp", {f.panda, f.a}, {}, strict);
    const PolicyReport& r = grasp.runToCompletion(*f.world);
    INFO(describe(r));
    CHECK(r.status == StepStatus::Failure);
    REQUIRE(r.failed_step);
    CHECK(r.reason.find("the simulation stalled") != std::string::npos);
    CHECK(r.steps.at(*r.failed_step).outcome.reason.find("stalled") != std::string::npos);
    CHECK(r.end_time - r.start_time < normal.end_time - normal.start_time);
    cut_times.push_back(r.end_time);
  }
  CHECK(cut_times[0] == cut_times[1]);
}

TEST_CASE("a reach to an unreachable point fails with an IK reason") {
  Fixture f;
  PolicyRunner far = f.runner("reach_far", {f.panda, f.a});
  const PolicyReport& r = far.runToCompletion(*f.world);
  CHECK(r.status == StepStatus::Failure);
  REQUIRE(r.failed_step);
  CHECK(*r.failed_step == 0);
  CHECK(r.reason.find("step 1 reach(panda, above(a.top, 1.5 m), 0 deg)") == 0);
  CHECK(r.reason.find("beyond the arm's reach") != std::string::npos);
  CHECK(r.end_time == r.start_time);  // failed before moving
}

// Issue 5's "picking an object out of reach fails", physically: the block lies at the table's
// far corner, 1.14 m from the base; top_grasp fails at its first reach, nothing is held and the
// block stays where it was.
TEST_CASE("top_grasp of a block out of reach fails with the reach reason and holds nothing") {
  Fixture f;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(0.98, 0.58, 0.02);
  f.world->setObjectPose(f.a, far);
  f.world->settle(0.2);
  const Eigen::Vector3d before = f.world->pose(f.a).translation();
  PolicyRunner grasp = f.runner("top_grasp", {f.panda, f.a});
  const PolicyReport& r = grasp.runToCompletion(*f.world);
  INFO(describe(r));
  CHECK(r.status == StepStatus::Failure);
  CHECK(r.reason.find("beyond the arm's reach") != std::string::npos);
  CHECK_FALSE(f.world->heldObject(f.panda));
  CHECK((f.world->pose(f.a).translation() - before).norm() < 0.002);
}

TEST_CASE("hyperparameter values are used, and bad bindings fail with a reason") {
  Fixture f;
  // approach = 5 cm: the block ends 5 cm up instead of the default 10.
  PolicyRunner low = f.runner("top_grasp", {f.panda, f.a}, {0.05, 0.0});
  REQUIRE(low.runToCompletion(*f.world).status == StepStatus::Success);
  CHECK(f.world->pose(f.a).translation().z() == doctest::Approx(0.07).epsilon(0.1));

  PolicyRunner wrong_objects = f.runner("top_grasp", {f.panda});
  CHECK(wrong_objects.runToCompletion(*f.world).status == StepStatus::Failure);
  CHECK(wrong_objects.report().reason == "policy 'top_grasp' takes 2 objects but 1 were bound");
  PolicyRunner wrong_values = f.runner("top_grasp", {f.panda, f.a}, {0.1});
  CHECK(wrong_values.runToCompletion(*f.world).status == StepStatus::Failure);
}

TEST_CASE("a new primitive runs once it is registered, and fails with a reason before") {
  Fixture f;
  f.world->setJointPositions(
      f.panda,
      (Eigen::VectorXd(7) << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4).finished());
  PolicyRunner unknown = f.runner("nudge_up", {f.panda});
  CHECK(unknown.runToCompletion(*f.world).status == StepStatus::Failure);
  CHECK(unknown.report().reason ==
        "step 1 nudge(panda, 0.02 m): the runtime has no primitive 'nudge'");

  PrimitiveRegistry extended = standardPrimitives();
  extended.add("nudge", {[](const std::vector<Value>& a, std::string* e) {
                           return makeLift(a.at(0).body, a.at(1).number);
                         },
                         {}});
  const double z = f.world->tcpPose(f.panda).translation().z();
  PolicyRunner known(*f.domain, *f.scene, f.policy("nudge_up"), PolicyBinding{{f.panda}, {}},
                     extended);
  CHECK(known.runToCompletion(*f.world).status == StepStatus::Success);
  CHECK(f.world->tcpPose(f.panda).translation().z() - z == doctest::Approx(0.02).epsilon(0.1));
}

TEST_CASE("halting stops the arm where it is") {
  Fixture f;
  PolicyRunner grasp = f.runner("top_grasp", {f.panda, f.a});
  CHECK(grasp.advance(*f.world, 0.6) == StepStatus::Running);
  grasp.halt(*f.world);
  CHECK(grasp.status() == StepStatus::Failure);
  CHECK(grasp.report().reason == "halted");
  const Eigen::Vector3d tcp = f.world->tcpPose(f.panda).translation();
  f.world->advance(1.0);
  CHECK((f.world->tcpPose(f.panda).translation() - tcp).norm() < 0.01);
}

}  // namespace
}  // namespace btgc::arm
