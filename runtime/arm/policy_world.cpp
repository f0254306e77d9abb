#include "runtime/arm/policy_world.h"

#include <doctest/doctest.h>

#include "compiler/base/file_system.h"
#include "compiler/check/check.h"

namespace btgc::arm::testing {

PolicyWorld::PolicyWorld(const std::string& name, const std::string& source) {
  RealFileSystem real;
  OverlayFileSystem fs(&real);
  fs.set("/virtual/" + name, source);
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  domain = Check("/virtual/" + name, fs, sources, options, diagnostics).domain;
  for (const Diagnostic& d : diagnostics.diagnostics()) MESSAGE(d.message);
  REQUIRE(domain);
  REQUIRE(!domain->scenes.empty());
  scene = &domain->scenes.at(0);
  sim::RobotModels robots = sim::loadSceneRobots(*scene, fs, sources, diagnostics);
  world = sim::World::build(*domain, *scene, robots, diagnostics);
  for (const Diagnostic& d : diagnostics.diagnostics()) MESSAGE(d.message);
  REQUIRE(world);
}

sim::BodyIndex PolicyWorld::body(const std::string& name) const {
  auto found = world->findBody(name);
  REQUIRE_MESSAGE(found, "no body " << name);
  return *found;
}

PolicyReport PolicyWorld::run(const std::string& policy, std::vector<sim::BodyIndex> objects,
                              std::vector<double> hyperparameters) {
  auto id = domain->findPolicy(policy);
  REQUIRE_MESSAGE(id, "no policy " << policy);
  PolicyRunner runner(*domain, *scene, domain->policies.at(*id),
                      PolicyBinding{std::move(objects), std::move(hyperparameters)});
  PolicyReport report = runner.runToCompletion(*world);
  MESSAGE(describe(report));
  return report;
}

}  // namespace btgc::arm::testing
