// pour_into (stdlib/std/household.btg): a Panda picks a full carton and tilts it over a cup;
// the liquid moves by the World's pour rule.
#include <doctest/doctest.h>

#include "compiler/check/check.h"
#include "runtime/arm/policy_runner.h"

namespace btgc::arm {
namespace {

const char* kSource = R"(domain pouring;
import "std/household.btg";

scene counter {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object milk: vessel = cylinder(3.5cm, 12cm) at (0.45, -0.15, 0.06) mass 0.3kg
    keypoint mouth = (0, 0, 6cm);
  object cup: vessel = cylinder(3.5cm, 12cm) at (0.5, 0.15, 0.06) mass 0.1kg
    keypoint mouth = (0, 0, 6cm);
}
)";

TEST_CASE("pour_into: a full carton tilted over the cup leaves both half full") {
  SourceMap sources;
  DiagnosticSink diagnostics;
  RealFileSystem real;
  OverlayFileSystem fs(&real);
  fs.set("/virtual/pouring.btg", kSource);
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  auto domain = Check("/virtual/pouring.btg", fs, sources, options, diagnostics).domain;
  for (const Diagnostic& d : diagnostics.diagnostics()) MESSAGE(d.message);
  REQUIRE(domain);
  const model::Scene& scene = domain->scenes.at(0);
  sim::RobotModels robots = sim::loadSceneRobots(scene, fs, sources, diagnostics);
  auto world = sim::World::build(*domain, scene, robots, diagnostics);
  REQUIRE(world);
  const sim::BodyIndex panda = *world->findBody("panda"), milk = *world->findBody("milk"),
                       cup = *world->findBody("cup");
  const double capacity = world->liquidCapacity(milk);
  world->setLiquidVolume(milk, capacity);
  auto run = [&](const char* name, std::vector<sim::BodyIndex> objects) {
    PolicyRunner runner(*domain, scene, domain->policies.at(*domain->findPolicy(name)),
                        PolicyBinding{std::move(objects), {}});
    PolicyReport report = runner.runToCompletion(*world);
    MESSAGE(describe(report));
    return report.status;
  };
  REQUIRE(run("top_grasp", {panda, milk}) == StepStatus::Success);
  CHECK(world->liquidVolume(milk) == doctest::Approx(capacity));  // carried upright: no spill
  REQUIRE(run("pour_into", {panda, milk, cup}) == StepStatus::Success);
  world->settle(0.5);
  CHECK(world->liquidVolume(milk) / capacity == doctest::Approx(0.5).epsilon(0.05));
  CHECK(world->liquidVolume(cup) / capacity == doctest::Approx(0.5).epsilon(0.05));
  CHECK(world->spilledVolume() / capacity < 0.02);
}

}  // namespace
}  // namespace btgc::arm
