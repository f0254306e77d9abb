// The state of one grounding run, shared by the proposer, the verifier and the refiner: the
// working domain, the schemas with their candidate and verified models, every trial run so far,
// the pool of physically reachable states, the hyperparameter search. Models and the input
// domain are immutable; everything that changes during a run lives here (Drake's Context).
#pragma once

#include <chrono>
#include <deque>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "compiler/ground/evidence.h"
#include "compiler/ground/ground.h"
#include "compiler/ground/policy_sampler.h"
#include "compiler/ground/schema.h"
#include "compiler/ground/trial.h"

namespace btgc::ground {

// An action model a policy was found for.
struct Verified {
  ActionModel model;
  model::PolicyId policy = model::kNone;
  std::vector<double> hyperparameters;
  bool from_cache = false;
};

struct SchemaState {
  Schema schema;
  LiteralSpace space;
  std::optional<ActionModel> candidate;  // proposed, not yet verified (H_E \ H)
  std::optional<Verified> verified;      // consistent with a policy (H)
  bool infeasible = false;
  std::string note;                      // why infeasible / last failure
  std::vector<std::size_t> trials;       // ids into GroundingContext::log
  std::vector<std::string> proposed;     // texts of every model proposed for it
  std::vector<std::string> rejected;     // texts of models whose verification failed
  std::vector<std::string> relaxations;  // relaxed models already tried
  std::vector<model::Literal> toggle_probed;  // consumed literals tried the other way round
  // Literals its experiments tried to make true and no trial did, once per such round: the
  // schemas tried less often go first.
  std::vector<model::Literal> sought_in_vain;
  // Preconditions trials showed it does without (dropped, or split off with a narrower type):
  // not to be added back by narrowing to a situation (evidence_model.h).
  std::vector<model::Literal> relaxed_away;
  // Deletes refinement found the policy makes and a model kept believing (Clear(s) for a place):
  // true of the policy, so every model induced for it later has them too.
  std::vector<model::Literal> stale_deletes;
  // What the last induction found an extension would stand in for (Holding(r, x), from
  // put_inside trials that held another object), and those the schema was probed with.
  std::optional<model::Literal> displaced;
  std::vector<model::Literal> displaced_probed;
  std::size_t refinements = 0;
  std::vector<model::Literal> required_add;  // literals planning contexts asked it to add
  std::vector<model::Literal> refused_add;   // ... whose models no policy matched: not again
  std::string cache_key;
};

// A trial to run, before it has a seed and a result.
struct TrialPlan {
  std::uint32_t schema = 0;
  std::uint32_t task_set = 0;
  std::vector<model::ObjectIndex> binding;
  model::PolicyId policy = model::kNone;
  std::vector<double> hyperparameters;
  std::vector<model::GroundLiteral> start;
  bool randomize_others = true;
  std::string purpose;
};

struct PoolState {
  std::uint32_t task_set = 0;
  State state;
  std::string origin;  // "init", "end of trial 12"
  bool sensed = false; // from a trial (all sensable atoms) rather than declared
  std::vector<Atom> made_true;  // the end of a trial: what its policy made true (new situations)
  // An initial state, or one the verified actions lead to from it (planned_states.h): where the
  // tasks' plans pass, so where a missing action is most likely to start.
  bool reachable = false;
};

class GroundingContext {
 public:
  GroundingContext(const model::Domain& input, TrialRunner& runner, const GroundOptions& options,
                   ProgressSink* progress);

  const model::Domain& input;
  model::Domain domain;  // working copy: derived schema names are interned here
  TrialRunner& runner;
  const GroundOptions& options;
  ProgressSink* progress_sink;

  // A deque: adding a schema (a specialization) keeps references to the others valid.
  std::deque<SchemaState> schemas;
  std::vector<bool> observable;  // per predicate: the runner senses it
  std::vector<bool> vocabulary;  // observable, and used by the task sets or changed by a trial
  // Observable and mentioned by the author (task sets, written models): the predicates whose
  // unlisted atoms a closed start makes false, and whose initial atoms the author declared.
  std::vector<bool> declared;
  // Per task set: initial atoms of predicates its author does not mention, as the world senses
  // them (InReach in a task set that never speaks of reach). Planning adds them to init.
  std::vector<std::vector<Atom>> sensed_init;

  // Whether models look at an atom the world senses: its predicate is in the vocabulary, and for
  // a predicate the author mentions, the atom is of a kind the author mentions — its objects'
  // types fit a declared init or goal atom, or a literal of a written model. InReach over
  // tables is, InReach over the cups on them is not, when the author only ever says which
  // tables an arm reaches. (Trials still sense everything: set-ups reproduce whole states.)
  bool relevant(std::uint32_t task_set, const Atom& atom) const;
  State relevantPart(std::uint32_t task_set, const State& state) const;
  Relevance relevance() const {
    return [this](std::uint32_t set, const Atom& a) { return relevant(set, a); };
  }
  // The same for a literal of a schema (by its parameters' types): what the model space holds.
  bool admissible(const model::ActionSchema& schema, const model::Literal& literal) const;
  std::deque<TrialRecord> log;
  std::vector<PoolState> pool;
  // Literals (task set, atom, negated) a start asked for that the runner could not set up:
  // with none of the pool's states agreeing, a start asking for one again likely fails too
  // (an arm's reach of the other arm's table, when neither base moves). See chooseStarts.
  std::set<std::tuple<std::uint32_t, Atom, bool>> unrealized;
  PolicySampler sampler;
  std::vector<Refinement> refinements;
  std::vector<std::string> notes;
  std::size_t cycle = 0;
  std::size_t candidates_proposed = 0, candidates_verified = 0;
  std::size_t consistent_trials = 0;
  std::mt19937_64 rng;

  // Runs the plans (in parallel), records them in the log and returns their ids in order.
  // Updates the vocabulary and the pool with what the trials sensed.
  std::vector<std::size_t> run(const std::vector<TrialPlan>& plans);
  // Lifted views of a schema's trials (optionally only those of one policy). A parameter the
  // policy is not given (Pour's surface s, a parameter added by extension) cannot influence the
  // trial, so its evidence holds under any value of it: the view binds such a parameter to the
  // object the start relates most to the other parameters (dst's support), which is the value
  // a model over it can speak of. The trial's own binding stays in the log.
  std::vector<model::ObjectIndex> relatedBinding(std::uint32_t schema, const TrialRecord& r) const;
  std::vector<LiftedTrial> lifted(std::uint32_t schema,
                                  model::PolicyId policy = model::kNone) const;
  // Records a proposal; false when the same model was rejected before, or is the schema's
  // candidate or verified model already.
  bool propose(std::uint32_t schema, const ActionModel& model, const std::string& why);
  void refresh(std::uint32_t schema);  // recompute the literal space after a vocabulary change
  // A new schema (a specialization of another); returns its index.
  std::uint32_t addSchema(Schema schema);
  // Replaces a derived schema's declaration (extra parameter); its trials are rebound.
  void extend(std::uint32_t schema, const Pattern& pattern, bool added);
  // False when the state is in the pool already (then only marked reachable, if it is).
  bool addPool(std::uint32_t task_set, const State& state, std::string origin, bool sensed,
               std::vector<Atom> made_true = {}, bool reachable = false);

  bool stopRequested() const;  // Ctrl-C or budget
  std::string stopReason() const;
  double elapsed() const;
  void report(const std::string& phase, const std::string& detail);
  // Decisions of the engine, line by line (btgc ground --trace); null: none.
  std::ostream* trace_sink = nullptr;
  void trace(const std::string& line) const;
  const model::TaskSet& taskSet(std::uint32_t i) const { return domain.task_sets.at(i); }
  std::string text(std::uint32_t schema, const ActionModel& model) const;

 private:
  void noteVocabulary(const TrialRecord& record);
  // Per task set: the kinds (predicate, then object types) of its declared init and goal atoms;
  // and the kinds (predicate, then parameter types) of the literals of written models.
  std::vector<std::set<std::vector<model::TypeId>>> ground_kinds_;
  std::vector<std::vector<model::TypeId>> written_kinds_;
  std::chrono::steady_clock::time_point start_;
  std::vector<std::size_t> per_schema_counter_;
};

}  // namespace btgc::ground
