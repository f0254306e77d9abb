// Test-only: a .btg source given in a test, checked against the stdlib, and the world built from
// its first scene; policies of that source run on it by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/base/source.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"
#include "runtime/arm/policy_runner.h"
#include "runtime/sim/world.h"

namespace btgc::arm::testing {

struct PolicyWorld {
  SourceMap sources;
  DiagnosticSink diagnostics;
  std::shared_ptr<const model::Domain> domain;
  const model::Scene* scene = nullptr;
  std::unique_ptr<sim::World> world;

  // Fails the test when the source has errors or its scene does not build.
  PolicyWorld(const std::string& name, const std::string& source);
  sim::BodyIndex body(const std::string& name) const;
  // Runs the named policy template to completion (its hyperparameters' defaults unless given)
  // and prints the report into the test log.
  PolicyReport run(const std::string& policy, std::vector<sim::BodyIndex> objects,
                   std::vector<double> hyperparameters = {});
};

}  // namespace btgc::arm::testing
