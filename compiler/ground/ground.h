// Ground phase: a Domain whose action models are complete, partial (holes `?`), defective or
// absent -> a complete and consistent BT system for its task sets (CABTO, Alg. 2).
//
//   propose models (planning contexts) -> sample policies (execution contexts) -> refine the
//   models no policy matches (both) -> plan every task with the verified actions -> repeat.
//
// Trials go through a TrialRunner (trial.h): the Simbody one in runtime/trial, a symbolic fake
// in compiler/ground/testing. Ground() itself writes no files; the driver's `btgc ground` writes
// the outputs (system_file.h, report.h) and keeps the cache (cache.h).
#pragma once

#include <atomic>
#include <iosfwd>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"
#include "compiler/ground/evidence.h"
#include "compiler/ground/schema.h"
#include "compiler/ground/trial.h"
#include "compiler/model/behavior_tree.h"
#include "compiler/model/domain.h"

namespace btgc::ground {

class ModelProposer;  // proposer.h
class VerifiedCache;  // cache.h

enum class ProposerKind : std::uint8_t { Contextual, Llm };

struct LlmOptions {
  std::string endpoint;  // "http://localhost:8080/v1" (chat/completions is appended)
  std::string model;     // "gpt-4o"
  std::string api_key;   // from OPENAI_API_KEY; empty: no Authorization header
  int max_retries = 3;   // answers that do not check are sent back with the diagnostics
  double timeout_seconds = 120;
  // The input, so that an answer is checked by the front end in place of the declarations it
  // replaces: the root file as read through `fs`, and the import search path.
  const FileSystem* fs = nullptr;
  std::string root;
  std::vector<std::string> import_paths;
};

struct GroundOptions {
  std::uint64_t seed = 1;
  unsigned jobs = 1;               // trials in parallel
  std::size_t max_trials = 12;     // N_max: trials per candidate model before refinement
  std::size_t confirmations = 4;   // consistent trials from distinct starts that verify a model
  double min_success_rate = 0.75;  // of the trials with the chosen hyperparameters
  std::size_t max_feedback_cycles = 6;  // plan -> propose rounds after the first
  std::size_t max_refinements = 4; // per schema
  double budget_seconds = 0;       // wall time; 0: none. On expiry the result is partial.
  ProposerKind proposer = ProposerKind::Contextual;
  bool use_planning_contexts = true;   // ablation: the paper's "w/o" (planner failures unseen)
  bool use_execution_contexts = true;  // ablation: blind hyperparameter sampling
  LlmOptions llm;
  // Ctrl-C: set from a signal handler thread; the engine stops at the next trial boundary.
  const std::atomic<bool>* stop = nullptr;
  std::ostream* trace = nullptr;  // every proposal, induction and verdict, line by line
};

// ---------- progress

struct Progress {
  std::string phase;          // "propose", "sample", "refine", "plan", "done"
  std::string detail;         // "Stack(r, x, y): 5/12 trials"
  std::size_t cycle = 0;      // feedback cycle
  std::size_t candidates = 0, verified = 0;
  std::size_t trials = 0, consistent = 0;
  double seconds = 0;
};

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void onProgress(const Progress& progress) = 0;
};

// ---------- results

struct TrialStats {
  std::size_t trials = 0;            // every trial of this action
  std::size_t applicable = 0;        // whose start satisfied the final pre
  std::size_t consistent = 0;        // ... and ended consistent with the final model
  std::size_t policy_failures = 0;   // a primitive failed
  std::size_t unrealized = 0;        // the start could not be set up
  std::string unrealized_problem;    // the first reason one could not
  double rate() const { return applicable ? double(consistent) / double(applicable) : 0; }
};

// One change the refiner made to a model, with the evidence that caused it.
struct Refinement {
  std::string action;   // "Stack"
  std::string kind;     // "added precondition", "corrected add effect", "added stale delete", ...
  std::string change;   // "Clear(y)"
  std::string evidence; // "Stack(panda, a, b) succeeded in 9/9 trials with Clear(b) and 0/7 without"
  std::size_t cycle = 0;
};

enum class ActionStatus : std::uint8_t { Verified, Unverified, Infeasible, Unused };
const char* actionStatusName(ActionStatus status);  // "verified", ...

struct GroundedAction {
  Schema schema;                 // as the user wrote it (or derived), before grounding
  ActionModel model;             // the final model (holes filled, corrections applied)
  ActionStatus status = ActionStatus::Unverified;
  model::PolicyId policy = model::kNone;
  std::vector<double> hyperparameters;
  TrialStats stats;
  std::vector<std::pair<std::string, TrialStats>> per_policy;  // template name -> stats
  bool from_cache = false;
  std::string note;              // why it is infeasible / unverified
  std::string cache_key;
};

struct TaskOutcome {
  std::uint32_t task_set = 0, task = 0;
  std::string name;              // "Blocks/hard"
  bool planned = false;
  std::optional<model::BehaviorTree> tree;
  std::vector<std::string> plan; // "Pick(panda, b, table)", ...
  std::string missing;           // when not planned: what the planning context says is missing
};

struct GroundResult {
  // The domain with the grounded models: holes filled, corrections applied, derived actions
  // added. Verified actions only; null when the input had errors.
  std::shared_ptr<const model::Domain> domain;
  std::vector<GroundedAction> actions;
  std::vector<TaskOutcome> tasks;
  std::vector<Refinement> refinements;
  bool complete = false;          // every task plans with verified actions
  bool consistent = false;        // every action the plans use is verified
  bool interrupted = false;       // budget or Ctrl-C: the result is partial
  std::string stopped_by;         // "budget", "interrupt", "exhausted", ""
  std::size_t feedback_cycles = 0;
  std::size_t candidates_proposed = 0, candidates_verified = 0;
  double model_space_log2 = 0;    // log2 of the typed model space (3 * literals, summed)
  std::size_t trials = 0;
  double seconds = 0;
  std::vector<std::string> notes; // init discrepancies, proposer messages
  std::vector<TrialRecord> trial_log;  // every trial, in the order they ran
  // Per task set: atoms the grounded models need that the author's init does not state (of a
  // predicate the task set never uses, or of a kind of objects its init never states for the
  // predicate: InReach of a block where init gives reach of tables), as the world senses them
  // initially. Planning used them; the grounded .btg adds them to init.
  std::vector<std::vector<model::GroundLiteral>> init_completions;

  double asr() const;  // tasks planned / tasks
  bool csr() const { return complete; }
};

// The one entry point. `cache` (may be null) supplies and receives verified actions.
GroundResult Ground(const model::Domain& domain, TrialRunner& runner, const GroundOptions& options,
                    ProgressSink* progress = nullptr, VerifiedCache* cache = nullptr);

}  // namespace btgc::ground
