// Test-only: a checked example (examples/*.btg) and fresh worlds built from its scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/base/source.h"
#include "compiler/model/domain.h"
#include "runtime/sense/physical_backend.h"
#include "runtime/sim/world.h"

namespace btgc::sense::testing {

struct Example {
  SourceMap sources;
  std::shared_ptr<const model::Domain> domain;
  const model::TaskSet* set = nullptr;
  const model::Scene* scene = nullptr;
  sim::RobotModels robots;

  // examples/<file> checked with the stdlib; its first task set. Fails the test on errors.
  explicit Example(const std::string& file);
  // A source given in the test (imports resolve against the stdlib), checked the same way.
  Example(const std::string& name, const std::string& source);
  std::unique_ptr<sim::World> world() const;  // fresh from the scene
  model::ObjectIndex object(const std::string& name) const;
  sim::BodyIndex body(const std::string& name) const;
  // "On(a, b)" -> a ground literal of the task set ("not On(a, b)" negated).
  model::GroundLiteral literal(const std::string& text) const;
};

// Runs the actions ("Pick(panda, a, table)") one after the other on the world, unguarded (a
// Sequence of action leaves: each policy runs to its end, as no goal halts it), then lets the
// world settle for 0.5 s. Returns the executions, each also printed into the test log.
std::vector<ExecutionRecord> runActions(const Example& e, sim::World& world,
                                        const PredicateSensor& sensor,
                                        const std::vector<std::string>& actions,
                                        double max_time = 40);

}  // namespace btgc::sense::testing
