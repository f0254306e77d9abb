// Completeness: plan every task with the current models (the planner of compiler/plan), and keep
// the planning contexts of the tasks that fail for the proposer.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/ground/grounding_context.h"
#include "compiler/plan/plan.h"

namespace btgc::ground {

enum class ModelSet : std::uint8_t {
  Verified,            // H: the actions a policy was found for
  WithCandidates,      // H_E: and the proposed ones (a candidate replaces a verified model)
};

struct FailedTask {
  std::uint32_t task_set = 0, task = 0;
  plan::PlanningContext context;
};

struct PlanCheck {
  std::shared_ptr<model::Domain> domain;     // the domain that was planned with
  std::vector<std::uint32_t> action_schema;  // per ActionId of `domain`: the schema index
  std::vector<TaskOutcome> tasks;
  std::vector<FailedTask> failed;
  std::size_t solved = 0;
  bool all() const { return failed.empty(); }
};

// The working domain with each schema's model in place of its declaration. Schemas without a
// model in `set` are left out.
std::shared_ptr<model::Domain> buildDomain(const GroundingContext& ctx, ModelSet set,
                                           std::vector<std::uint32_t>* action_schema = nullptr);

PlanCheck planAll(const GroundingContext& ctx, ModelSet set);
// How many tasks of all task sets plan under `domain` (for what-if questions on its models);
// with `only`, how many of those tasks (the failed ones: a what-if that drops a precondition
// cannot make a planned task fail, and proving a failure is the expensive search).
std::size_t tasksSolved(const model::Domain& domain, const std::vector<FailedTask>* only = nullptr);

// What a planning context says is missing, in a sentence or a few ("no action adds On(a, b);
// Stack(panda, a, b) would, but needs Clear(b)").
std::string describeContext(const model::Domain& domain, const model::TaskSet& set,
                            const plan::PlanningContext& context);

}  // namespace btgc::ground
