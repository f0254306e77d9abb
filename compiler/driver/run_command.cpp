#include "compiler/driver/run_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <ostream>
#include <sstream>

#include "compiler/base/atomic_file.h"
#include "compiler/check/check.h"
#include "compiler/ground/system_file.h"
#include "compiler/plan/plan.h"
#include "runtime/bt/bt.h"
#include "runtime/bt/trace.h"
#include "runtime/bt/xml_tree.h"
#include "runtime/sense/physical_backend.h"
#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"
#include "runtime/sim/world.h"

namespace btgc::driver {

namespace {

// "   7.10 s" for the timeline's column, "7.10 s" (width 0) in sentences.
std::string seconds(double t, int width = 7) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%*.2f s", width, t);
  return buffer;
}

// The condition atoms a run watches: every condition under `node`, positive, each once, in
// first-seen order. Returns whether `node` itself was new.
bool collectAtoms(const model::BtNode& node, std::vector<model::BtNode>& atoms) {
  bool added = false;
  if (node.kind == model::BtNode::Kind::Condition) {
    model::BtNode atom = node;
    atom.negated = false;
    const bool seen = std::any_of(atoms.begin(), atoms.end(), [&](const model::BtNode& a) {
      return a.id == atom.id && a.args == atom.args;
    });
    if (!seen) atoms.push_back(atom);
    added = !seen;
  }
  for (const model::BtNode& child : node.children) collectAtoms(child, atoms);
  return added;
}

// Prints what a user wants to follow: actions starting, finishing, failing and being halted, and
// the watched atoms whose sensed value changed since the previous tick.
class Timeline final : public bt::TickObserver {
 public:
  Timeline(std::ostream& out, const sense::PredicateSensor& sensor, const sim::World& world,
           std::vector<model::BtNode> atoms, const sense::PhysicalOptions& physical)
      : out_(out),
        sensor_(sensor),
        world_(world),
        physical_(physical),
        atoms_(std::move(atoms)),
        values_(atoms_.size(), -1) {}

  void onTick(const bt::RunContext& run, const bt::TickRecord& record) override {
    const bt::LeafNames names{&sensor_.domain(), &sensor_.taskSet()};
    std::string changed;
    for (std::size_t i = 0; i < atoms_.size(); ++i) {
      const std::optional<bool> now = sensor_.holds(world_, atoms_[i].id, atoms_[i].args);
      const int value = now ? int(*now) : 2;
      if (value == values_[i]) continue;
      const bool first = values_[i] < 0;
      values_[i] = value;
      if (first && value != 1) continue;  // the first line lists what holds
      changed += (changed.empty() ? "" : ", ");
      changed += (value == 0 ? "not " : "") + bt::leafLabel(atoms_[i], names);
      if (value == 2) changed += " (cannot be sensed)";
    }
    if (!changed.empty()) {
      out_ << seconds(record.time) << (record.tick == 1 ? "  state   " : "  sensed  ") << changed
           << '\n';
    }
    const bt::Tree& tree = run.tree();
    // Nodes that succeeded this tick: an action halted under one of them was stopped because
    // the goal it works for is sensed (its ReactiveFallback succeeded), not because it failed.
    std::vector<bool> succeeded(tree.size(), false);
    for (const bt::StatusChange& c : *record.changes) {
      if (c.to == bt::NodeStatus::Success) succeeded[c.node] = true;
    }
    for (const bt::StatusChange& c : *record.changes) {
      if (tree.kind(c.node) != model::BtNode::Kind::Action) continue;
      const std::string& label = tree.label(c.node);
      if (c.from == bt::NodeStatus::Idle && c.to == bt::NodeStatus::Running) {
        out_ << seconds(record.time) << "  start   " << label << policyOf(tree.data(c.node))
             << '\n';
      } else if (c.to == bt::NodeStatus::Success) {
        out_ << seconds(record.time) << "  done    " << label << '\n';
      } else if (c.to == bt::NodeStatus::Failure) {
        out_ << seconds(record.time) << "  failed  " << label
             << (c.reason.empty() ? "" : ": " + c.reason) << '\n';
      } else if (c.from == bt::NodeStatus::Running && c.to == bt::NodeStatus::Idle) {
        bool goal_reached = false;
        for (bt::NodeIndex n = tree.parent(c.node); n != model::kNone; n = tree.parent(n)) {
          goal_reached = goal_reached || succeeded[n];
        }
        out_ << seconds(record.time) << (goal_reached ? "  done    " : "  halted  ") << label
             << (goal_reached ? " (its goal is sensed; the rest of the policy is skipped)" : "")
             << '\n';
      }
    }
  }

 private:
  // The template the backend runs: the one chosen for the action (--system), else its first.
  std::string policyOf(const model::BtNode& action) const {
    const model::Domain& domain = sensor_.domain();
    auto chosen = physical_.policies.find(action.id);
    if (chosen != physical_.policies.end())
      return " with " + domain.nameOf(domain.policies[chosen->second.policy].name);
    if (action.id >= domain.actions.size() || domain.actions[action.id].policies.empty()) return "";
    return " with " + domain.nameOf(domain.policies[domain.actions[action.id].policies[0]].name);
  }

  std::ostream& out_;
  const sense::PredicateSensor& sensor_;
  const sim::World& world_;
  const sense::PhysicalOptions& physical_;
  std::vector<model::BtNode> atoms_;
  std::vector<int> values_;  // -1 unknown, 0 false, 1 true, 2 cannot be sensed
};

class BothObservers final : public bt::TickObserver {
 public:
  BothObservers(bt::TickObserver& a, bt::TickObserver* b) : a_(a), b_(b) {}
  void onTick(const bt::RunContext& run, const bt::TickRecord& record) override {
    a_.onTick(run, record);
    if (b_) b_->onTick(run, record);
  }

 private:
  bt::TickObserver& a_;
  bt::TickObserver* b_;
};

// Where a task lives: --tasks SET, else the one task set that has a task of that name.
struct TaskRef {
  std::uint32_t set = model::kNone;
  std::uint32_t task = model::kNone;
};

std::optional<TaskRef> findTask(const model::Domain& domain, const RunCommandOptions& options,
                                std::string& problem) {
  std::vector<TaskRef> found;
  std::string all;
  for (std::uint32_t s = 0; s < domain.task_sets.size(); ++s) {
    const model::TaskSet& set = domain.task_sets[s];
    if (!options.task_set.empty() && domain.nameOf(set.name) != options.task_set) continue;
    for (std::uint32_t t = 0; t < set.tasks.size(); ++t) {
      const std::string name = domain.nameOf(set.tasks[t].name);
      all += (all.empty() ? "" : ", ") + domain.nameOf(set.name) + "." + name;
      if (name == options.task) found.push_back({s, t});
    }
  }
  if (found.size() == 1) return found[0];
  if (!options.task_set.empty() && all.empty()) {
    problem = "no task set '" + options.task_set + "'";
  } else if (found.empty()) {
    problem = "no task '" + options.task + "'" + (all.empty() ? "" : "; the tasks are " + all);
  } else {
    problem = "several task sets have a task '" + options.task + "'; choose one with --tasks";
  }
  return std::nullopt;
}

// `path`'s folder ("" for a bare file name) and `name` resolved against it.
std::string besides(const std::string& path, const std::string& name) {
  if (name.empty() || name[0] == '/') return name;
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? name : path.substr(0, slash + 1) + name;
}

}  // namespace

int RunRun(const RunCommandOptions& given, DriverContext& context) {
  if (given.file.empty() == given.system.empty())
    return context.usageError("run", given.file.empty()
                                         ? "give the .btg FILE to run, or --system DIR/system.json"
                                         : "give FILE or --system, not both");
  RunCommandOptions options = given;
  std::optional<ground::SystemFile> system;
  if (!given.system.empty()) {
    FileSystem::Status status;
    std::string reason, error;
    std::optional<std::string> text = context.fs.read(given.system, status, reason);
    if (!text) return context.usageError("run", "cannot read " + given.system + ": " + reason);
    system = ground::readSystem(*text, &error);
    if (!system) return context.usageError("run", given.system + ": " + error);
    options.file = besides(given.system, system->source);
    if (options.tree.empty())
      if (auto t = system->tree(given.task_set, given.task)) options.tree = besides(given.system, *t);
  }
  if (!(options.max_time > 0)) return context.usageError("run", "--max-time must be positive");
  if (!(options.tick_period > 0)) return context.usageError("run", "--tick must be positive");
  DiagnosticReporter reporter(context, options.compile);
  SourceMap sources;
  DiagnosticSink diags;
  auto stop = [&](ExitCode code) {
    reporter.add(sources, diags, options.file);
    reporter.finish();
    return static_cast<int>(reporter.errorCount() > 0 ? ExitCode::InputErrors : code);
  };

  CheckResult checked =
      Check(options.file, context.fs, sources, context.checkOptions(options.compile), diags);
  if (!checked.domain) return stop(ExitCode::InputErrors);
  const model::Domain& domain = *checked.domain;
  std::string problem;
  const std::optional<TaskRef> ref = findTask(domain, options, problem);
  if (!ref) {
    stop(ExitCode::Ok);
    return context.usageError("run", problem);
  }
  const model::TaskSet& set = domain.task_sets[ref->set];
  const model::Task& task = set.tasks[ref->task];
  if (set.scene == model::kNone) {
    stop(ExitCode::Ok);
    return context.usageError("run",
                              "task set '" + domain.nameOf(set.name) + "' has no scene to run in");
  }
  const model::Scene& scene = domain.scenes[set.scene];

  // ---- the tree: planned, or read from --tree
  std::optional<model::BehaviorTree> tree;
  std::string origin;
  if (!options.tree.empty()) {
    FileSystem::Status status;
    std::string reason;
    std::optional<std::string> text = context.fs.read(options.tree, status, reason);
    if (!text) {
      diags.report(DiagnosticKind::FileNotFound, Span{sources.add(options.tree, ""), 0, 0},
                   {options.tree, reason});
      return stop(ExitCode::InputErrors);
    }
    const FileId file = sources.add(options.tree, std::move(*text));
    tree = bt::readTreeXml(file, sources, domain, ref->set, ref->task, diags);
    if (!tree) return stop(ExitCode::InputErrors);
    origin = "read from " + options.tree;
  } else {
    plan::PlanOptions plan_options;
    plan_options.tasks = {ref->task};
    plan::PlanResult planned = plan::Plan(domain, ref->set, plan_options);
    const plan::TaskPlan& result = planned.tasks.at(0);
    if (!result.tree) {
      stop(ExitCode::Ok);
      context.out << "task " << options.task << " cannot be planned with these action models; "
                  << "`btgc plan " << options.file << " --task " << options.task
                  << "` explains why\n";
      return static_cast<int>(ExitCode::GroundingIncomplete);
    }
    tree = result.tree;
    const std::size_t n = result.plan.size();
    origin = "planned, " + std::to_string(n) + (n == 1 ? " action" : " actions");
  }

  // ---- the world, and what the run senses
  sim::RobotModels robots = sim::loadSceneRobots(scene, context.fs, sources, diags);
  std::unique_ptr<sim::World> world =
      diags.hasErrors() ? nullptr : sim::World::build(domain, scene, robots, diags);
  if (!world) return stop(ExitCode::InputErrors);
  sense::PredicateSensor sensor(domain, set);
  // Every goal literal and tree condition must be sensable; each atom is diagnosed once, at the
  // goal that names it when there is one.
  std::vector<model::BtNode> atoms;
  std::vector<Span> spans;
  for (const model::GroundLiteral& goal : task.goal) {
    model::BtNode atom;
    atom.kind = model::BtNode::Kind::Condition;
    atom.id = goal.predicate;
    atom.args = goal.args;
    if (collectAtoms(atom, atoms)) spans.push_back(goal.span);
  }
  collectAtoms(tree->root, atoms);
  spans.resize(atoms.size());
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    sensor.diagnose(atoms[i].id, atoms[i].args, spans[i], diags);
  }
  if (diags.hasErrors()) return stop(ExitCode::InputErrors);
  reporter.add(sources, diags, options.file);  // warnings, if any
  diags = DiagnosticSink();

  bt::Tree executable(tree->root, {&domain, &set});
  std::ostream& out = context.out;
  out << "run " << domain.nameOf(set.name) << "." << options.task << " in scene "
      << domain.nameOf(scene.name) << ": tree " << origin << ", " << executable.size()
      << (executable.size() == 1 ? " node" : " nodes") << "; seed " << options.seed << "\n";

  // The scene is the physical truth, init the symbolic claim: when they disagree the scene is
  // set up to match init (seeded), so the run starts where the plan assumes.
  std::vector<std::string> mismatched;
  for (const model::GroundLiteral& lit : set.init) {
    std::optional<bool> value = sensor.holds(*world, lit.predicate, lit.args);
    if (value && *value == lit.negated) mismatched.push_back(domain.toString(lit, set));
  }
  if (!mismatched.empty()) {
    sense::RealizeOptions realize;
    realize.seed = options.seed;
    realize.closed_world = true;
    const sense::RealizeResult r = sense::realizeState(*world, sensor, set.init, realize);
    out << "note: the scene does not show " << mismatched.size()
        << " init literal(s); set up to match init" << (r.ok ? "" : " with problems:") << '\n';
    for (const std::string& p : r.problems) out << "  " << p << '\n';
  }

  // A grounded system runs each action with the template and hyperparameters grounding chose.
  sense::PhysicalOptions physical;
  if (system) {
    for (const auto& [name, choice] : system->actions) {
      const std::optional<model::ActionId> action = domain.findAction(name);
      const std::optional<model::PolicyId> policy = domain.findPolicy(choice.policy);
      if (!action || !policy) continue;
      sense::PolicyChoice chosen{*policy, {}};
      for (const model::HyperParam& h : domain.policies[*policy].hyperparams) {
        auto value = choice.hyperparameters.find(domain.nameOf(h.name));
        chosen.hyperparameters.push_back(value != choice.hyperparameters.end() ? value->second
                                                                               : h.default_value);
      }
      physical.policies[*action] = chosen;
    }
  }
  sense::PhysicalBackend backend(*world, sensor, physical);
  Timeline timeline(out, sensor, *world, atoms, physical);
  std::ostringstream trace_text;
  std::unique_ptr<bt::TraceRecorder> recorder;
  if (!options.record.empty()) recorder = std::make_unique<bt::TraceRecorder>(trace_text);
  BothObservers observers(timeline, recorder.get());
  bt::RunOptions run_options;
  run_options.tick_period = options.tick_period;
  run_options.max_time = options.max_time;
  run_options.settle_time = 0.5;  // a released object lands before a failure is final (bt.h)
  const bt::RunResult result = bt::run(executable, backend, run_options, &observers);

  if (recorder) {
    std::string error;
    if (!writeFileAtomically(options.record, trace_text.str(), error)) {
      context.err << "btgc run: error: " << error << '\n';
    }
  }
  std::string unmet;
  for (const model::GroundLiteral& goal : task.goal) {
    std::optional<bool> value = sensor.holds(*world, goal.predicate, goal.args);
    if (!value || *value == goal.negated)
      unmet += (unmet.empty() ? "" : ", ") + domain.toString(goal, set);
  }
  const bool success = result.status == bt::NodeStatus::Success && unmet.empty();
  out << (success ? "SUCCESS" : "FAILURE") << " after " << seconds(result.time, 0)
      << " of simulated time (" << result.ticks << (result.ticks == 1 ? " tick)" : " ticks)");
  if (!result.fault.empty())
    out << ": " << result.fault;
  else if (result.timed_out)
    out << ": the time limit of " << options.max_time << " s passed";
  else if (result.status == bt::NodeStatus::Failure)
    out << ": the tree failed";
  if (!unmet.empty()) out << "; goal not reached: " << unmet;
  out << '\n';
  for (const std::string& label : backend.unsensed()) {
    out << "note: " << label << " could not be sensed and read as false\n";
  }
  reporter.finish();
  return static_cast<int>(success ? ExitCode::Ok : ExitCode::TaskFailed);
}

}  // namespace btgc::driver
