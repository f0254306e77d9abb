// Private to compiler/ground, included only by contextual_proposer.cpp and
// contextual_relaxation.cpp: the contextual proposer's class (what it does is said at the top of
// contextual_proposer.cpp). It is one class over two files, so that each reads in one sitting:
// contextual_proposer.cpp proposes models from the evidence and follows the planning contexts;
// contextual_relaxation.cpp tries an action without a precondition that blocks plans. The two
// call each other (a planning context asks for a relaxation, a relaxation probes and proposes),
// so the class, kTargetedTrials and spend() are declared here, in a namespace of their own (no
// name of them in btgc::ground); what one file uses alone stays in that file.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/completeness.h"
#include "compiler/ground/contrast.h"
#include "compiler/ground/proposer.h"
#include "compiler/ground/start_states.h"
#include "compiler/ground/verifier.h"

namespace btgc::ground::detail {

using model::GroundLiteral;
using model::Literal;
using model::ObjectIndex;
using model::Term;

constexpr std::size_t kTargetedTrials = 4;   // per schema and needed literal

// A probe may run more trials than the budget has left (a batch is not cut): the budget stops at
// zero, it does not wrap round to "unlimited".
inline void spend(std::size_t& budget, std::size_t trials) { budget -= std::min(budget, trials); }

class ContextualProposer : public ModelProposer {
 public:
  std::string name() const override;
  std::size_t propose(GroundingContext& ctx, const PlanCheck* check) override;
  RefinementProposal refine(GroundingContext& ctx, std::uint32_t schema, const ActionModel& model,
                            const VerificationOutcome& outcome) override;

 private:
  // ---- evidence for one schema (contextual_proposer.cpp)
  bool neverRanThrough(const GroundingContext& ctx, std::uint32_t schema) const;
  bool neverChanged(const GroundingContext& ctx, std::uint32_t schema) const;
  std::size_t effectiveTrials(const GroundingContext& ctx, std::uint32_t schema) const;
  static StartQuery startsWhere(std::uint32_t schema, std::size_t count,
                                std::vector<Literal> holds);
  std::size_t probe(GroundingContext& ctx, const StartQuery& q, const std::string& purpose);
  std::size_t proposeFromEvidence(GroundingContext& ctx, std::uint32_t schema, bool blind);

  // ---- planning contexts (contextual_proposer.cpp)
  const ActionModel* currentModel(const GroundingContext& ctx, std::uint32_t schema) const;
  std::optional<std::vector<ObjectIndex>> partialBinding(const GroundingContext& ctx,
                                                         const model::TaskSet& set,
                                                         const model::ActionSchema& decl,
                                                         const Literal& lifted,
                                                         const GroundLiteral& ground) const;
  // A schema that may add a needed literal: its lifted form, and the objects it binds.
  struct Option {
    std::uint32_t schema;
    Literal lifted;
    std::vector<ObjectIndex> partial;
  };
  bool enoughOfType(GroundingContext& ctx, const Option& o, const GroundLiteral& needed,
                    const model::TaskSet& set, std::size_t& budget);
  // Some schema should add `needed`. `unmodelled_only`: only where a model adds it through
  // one parameter and its trials made it true through another.
  std::size_t seekAchiever(GroundingContext& ctx, std::uint32_t task_set,
                           const GroundLiteral& needed, std::size_t& budget,
                           bool unmodelled_only = false);
  std::size_t toggledBack(GroundingContext& ctx, std::uint32_t schema, const Literal& consumed,
                          const std::vector<ObjectIndex>& partial, const GroundLiteral& needed,
                          const model::TaskSet& set, std::size_t& budget);
  std::vector<std::vector<Literal>> experimentStarts(const GroundingContext& ctx,
                                                     std::uint32_t schema,
                                                     const Literal& wanted) const;
  std::optional<std::size_t> requireAddOfType(GroundingContext& ctx, std::uint32_t schema,
                                              const Literal& lifted, const GroundLiteral& needed,
                                              const model::TaskSet& set);
  std::size_t requireAdd(GroundingContext& ctx, std::uint32_t schema, const Literal& lifted,
                         const GroundLiteral& needed, const model::TaskSet& set);
  std::size_t useContext(GroundingContext& ctx, const PlanCheck& check, const FailedTask& f,
                         std::size_t& budget);

  // ---- relaxation (contextual_relaxation.cpp)
  std::size_t relax(GroundingContext& ctx, const PlanCheck& check, const plan::ActionInstance& a,
                    const GroundLiteral& blocking, std::uint32_t task_set, std::size_t& budget);
  bool relaxationTried(const GroundingContext& ctx, std::uint32_t schema, const ActionModel& model,
                       const Literal& pre) const;
  std::size_t relaxLifted(GroundingContext& ctx, std::uint32_t schema, const Literal pre,
                          std::size_t& budget);
  std::size_t probeRelaxation(GroundingContext& ctx, const StartQuery& q,
                              const ActionModel& relaxed, const std::string& purpose,
                              std::vector<std::size_t>& ids, std::vector<JudgedTrial>& judged,
                              std::size_t& unchanged);
  void addStaleDeletes(GroundingContext& ctx, std::uint32_t schema, const std::string& name,
                       const ActionModel& unrelaxed, ActionModel& relaxed,
                       const std::vector<JudgedTrial>& judged, const Literal& dropped_literal);
  std::size_t reinduceWithout(GroundingContext& ctx, std::uint32_t schema, const Literal& pre,
                              const std::vector<std::size_t>& ids);
  std::size_t proposeVariant(GroundingContext& ctx, std::uint32_t schema, const ActionModel& m,
                             const std::string& why, const ActionModel verified,
                             const std::string& kept_as);
  std::optional<std::uint32_t> findSchema(const GroundingContext& ctx,
                                          const std::string& name) const;
  void splitByType(GroundingContext& ctx, std::uint32_t schema, const ActionModel& model);
  std::string copyName(const GroundingContext& ctx, std::uint32_t schema, std::uint32_t param,
                       model::TypeId type) const;
  std::optional<std::uint32_t> addTypedCopy(GroundingContext& ctx, std::uint32_t schema,
                                            std::uint32_t param, model::TypeId type);
  // A parameter and a narrower type under which the trials were consistent often enough to
  // verify a model (at least two of them); the type with the most consistent trials wins.
  struct TypeSplit {
    std::uint32_t param = 0;
    model::TypeId type = model::kNone;
    std::size_t consistent = 0, trials = 0;  // of the judged trials binding a `type` to `param`
  };
  std::optional<TypeSplit> splitType(const GroundingContext& ctx, std::uint32_t schema,
                                     const std::vector<JudgedTrial>& judged, double rate) const;
  std::size_t relaxDeadPreconditions(GroundingContext& ctx, std::size_t& budget);
  std::size_t relaxWhatIf(GroundingContext& ctx, const PlanCheck& check, std::size_t& budget,
                          std::size_t attempts);

  // What-if answers of the current round: tasks that plan with action k (of the round's planning
  // domain) without the precondition named.
  std::map<std::string, std::size_t> what_if_solved_;
};

}  // namespace btgc::ground::detail
