#include "compiler/driver/plan_command.h"

#include <cstdio>
#include <ostream>

#include "compiler/base/atomic_file.h"
#include "compiler/check/check.h"
#include "compiler/emit/emit.h"
#include "runtime/bt/bt.h"
#include "runtime/bt/symbolic_backend.h"

namespace btgc::driver {

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

TreeFormat formatFor(const PlanCommandOptions& options) {
  if (options.format != TreeFormat::Auto) return options.format;
  if (endsWith(options.output, ".xml")) return TreeFormat::Xml;
  if (endsWith(options.output, ".dot") || endsWith(options.output, ".gv")) return TreeFormat::Dot;
  if (endsWith(options.output, ".json")) return TreeFormat::Json;
  return TreeFormat::Text;
}

// The symbolic world of a grounded task set, for the executor: positive atoms only (a complement
// fact is the absence of its atom), so the executor's state is the planner's minus complements.
struct SymbolicWorld {
  bt::SymbolicModel model;
  std::vector<bt::AtomId> init;
};

SymbolicWorld symbolicWorld(const plan::SymbolicTask& task, const model::Domain& domain,
                            const model::TaskSet& set) {
  SymbolicWorld world;
  world.model.names = {&domain, &set};
  std::vector<bt::AtomId> atom(task.numFacts(), model::kNone);
  for (plan::FactId f = 0; f < task.numFacts(); ++f)
    if (!task.facts[f].negated)
      atom[f] = world.model.atoms.intern({task.facts[f].predicate, task.facts[f].args});
  for (const plan::GroundAction& a : task.actions) {
    bt::GroundActionModel g;
    g.action = a.schema;
    g.args = a.args;
    for (plan::FactId f : a.pre)
      if (task.facts[f].negated) g.pre_absent.push_back(atom[task.facts[f].complement]);
      else g.pre.push_back(atom[f]);
    for (plan::FactId f : a.add)
      if (!task.facts[f].negated) g.add.push_back(atom[f]);
    for (plan::FactId f : a.del)
      if (!task.facts[f].negated) g.del.push_back(atom[f]);
    world.model.actions.push_back(std::move(g));
  }
  for (plan::FactId f : task.init)
    if (!task.facts[f].negated) world.init.push_back(atom[f]);
  return world;
}

// Ticks every tree of `result` from the initial state; prints a line for each failure (and for
// each success with --stats). Returns the number of trees that did not reach their goal.
std::size_t simulate(const model::Domain& domain, const plan::PlanResult& result, bool verbose,
                     DriverContext& context) {
  const model::TaskSet& set = domain.task_sets[result.task_set];
  plan::GroundingResult grounding = plan::Ground(domain, result.task_set);
  SymbolicWorld world = symbolicWorld(grounding.task, domain, set);
  std::size_t failures = 0;
  for (const plan::TaskPlan& t : result.tasks) {
    if (!t.tree) continue;
    bt::Tree tree(t.tree->root, {&domain, &set});
    bt::SymbolicBackend backend(world.model, bt::SymbolicState(world.init));
    bt::RunOptions run_options;
    run_options.max_time = run_options.tick_period * (100 + 10 * t.plan.size());
    bt::RunResult run = bt::run(tree, backend, run_options);
    bool reached = run.status == bt::NodeStatus::Success;
    for (const plan::Goal& goal : grounding.task.goals) {
      if (goal.task != t.task) continue;
      for (plan::FactId f : goal.facts) {
        const plan::Fact& fact = grounding.task.facts[f];
        auto a = world.model.atoms.find(fact.predicate, fact.args);
        bool holds = a && backend.state().has(*a);
        reached &= holds != fact.negated;
      }
    }
    std::string name = domain.nameOf(set.name) + "/" + domain.nameOf(set.tasks[t.task].name);
    if (!reached) {
      ++failures;
      context.err << "btgc plan: simulated " << name << ": the tree did not reach the goal ("
                  << bt::statusName(run.status) << " after " << run.ticks << " ticks)\n";
    } else if (verbose) {
      context.err << "simulated " << name << ": goal reached in " << run.ticks << " ticks\n";
    }
  }
  return failures;
}

std::string milliseconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f ms", seconds * 1e3);
  return text;
}

void printStats(const model::Domain& domain, const plan::PlanResult& result, DriverContext& context) {
  const model::TaskSet& set = domain.task_sets[result.task_set];
  const plan::GroundingSummary& g = result.grounding;
  context.err << domain.nameOf(set.name) << ": " << g.facts << " facts, " << g.actions
              << " ground actions, " << g.mutex_pairs << " mutex pairs ("
              << milliseconds(g.seconds) << ")\n";
  for (const plan::TaskPlan& t : result.tasks) {
    context.err << "  " << domain.nameOf(set.tasks[t.task].name) << ": ";
    if (t.outcome == plan::SearchOutcome::Solved) context.err << "cost " << t.cost << ", ";
    else context.err << "no tree, ";
    context.err << t.stats.expanded << " expanded, " << t.stats.generated << " generated, "
                << milliseconds(t.stats.seconds) << "\n";
  }
}

}  // namespace

PlannedFile planFile(const std::string& file, const TaskSelection& selection,
                     const plan::PlanOptions& options, const CompileOptions& compile,
                     const std::string& command, DriverContext& context, bool plan_tasks) {
  PlannedFile planned;
  {
    DiagnosticReporter reporter(context, compile);
    SourceMap sources;
    DiagnosticSink diagnostics;
    CheckResult checked = Check(file, context.fs, sources, context.checkOptions(compile), diagnostics);
    reporter.add(sources, diagnostics, file);
    reporter.finish();
    if (!checked.domain || reporter.exitCode() != ExitCode::Ok) {
      planned.exit_code = static_cast<int>(ExitCode::InputErrors);
      return planned;
    }
    planned.domain = checked.domain;
  }
  const model::Domain& d = *planned.domain;

  std::vector<std::uint32_t> sets;
  std::vector<std::string> set_names;
  for (const model::TaskSet& s : d.task_sets) set_names.push_back(d.nameOf(s.name));
  if (!selection.task_set.empty()) {
    auto found = d.findTaskSet(selection.task_set);
    if (!found) {
      planned.exit_code = context.usageError(
          command, "no task set '" + selection.task_set + "' in " + file +
                       (set_names.empty() ? "" : " (it has: " + joinNames(set_names) + ")"));
      return planned;
    }
    sets.push_back(*found);
  } else {
    for (std::uint32_t s = 0; s < d.task_sets.size(); ++s) sets.push_back(s);
  }
  if (sets.empty()) {
    planned.exit_code = context.usageError(command, file + " declares no task set to plan");
    return planned;
  }

  // Each named task must be in exactly one of the candidate sets.
  std::vector<std::vector<std::uint32_t>> tasks_of(d.task_sets.size());
  for (const std::string& name : selection.tasks) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> hits;
    for (std::uint32_t s : sets)
      for (std::uint32_t t = 0; t < d.task_sets[s].tasks.size(); ++t)
        if (d.nameOf(d.task_sets[s].tasks[t].name) == name) hits.push_back({s, t});
    if (hits.empty()) {
      planned.exit_code = context.usageError(command, "no task '" + name + "' in " + file);
      return planned;
    }
    if (hits.size() > 1) {
      std::vector<std::string> where;
      for (const auto& h : hits) where.push_back(set_names[h.first]);
      planned.exit_code = context.usageError(
          command, "task '" + name + "' is in the task sets " + joinNames(where) +
                       "; choose one with --tasks");
      return planned;
    }
    tasks_of[hits[0].first].push_back(hits[0].second);
  }
  for (std::uint32_t s : sets) {
    if (!plan_tasks) break;
    if (!selection.tasks.empty() && tasks_of[s].empty()) continue;
    plan::PlanOptions set_options = options;
    set_options.tasks = tasks_of[s];
    planned.results.push_back(plan::Plan(d, s, set_options));
  }
  return planned;
}

std::size_t reportUnsolved(const PlannedFile& planned, DriverContext& context) {
  const model::Domain& d = *planned.domain;
  std::size_t unsolved = 0;
  for (const plan::PlanResult& r : planned.results) {
    const model::TaskSet& set = d.task_sets[r.task_set];
    for (const plan::TaskPlan& t : r.tasks) {
      if (!t.context) continue;
      ++unsolved;
      context.err << emit::ContextText(d, set, d.nameOf(set.tasks[t.task].name), *t.context);
    }
  }
  return unsolved;
}

int RunPlan(const PlanCommandOptions& options, DriverContext& context) {
  if (options.all && !options.selection.tasks.empty())
    return context.usageError("plan", "--all and --task exclude each other");
  plan::PlanOptions plan_options;
  plan_options.search.mode = options.search;
  plan_options.search.weight = options.weight;
  plan_options.search.max_expansions = options.max_expansions;
  plan_options.tree.scope = options.tree;
  PlannedFile planned =
      planFile(options.file, options.selection, plan_options, options.compile, "plan", context);
  if (planned.exit_code != 0) return planned.exit_code;
  const model::Domain& d = *planned.domain;

  std::vector<model::BehaviorTree> trees;
  for (const plan::PlanResult& r : planned.results)
    for (const plan::TaskPlan& t : r.tasks)
      if (t.tree) trees.push_back(*t.tree);
  TreeFormat format = formatFor(options);
  std::string text;
  switch (format) {
    case TreeFormat::Auto:
    case TreeFormat::Text: text = emit::Text(d, trees); break;
    case TreeFormat::Xml: text = emit::BtcppXml(d, trees); break;
    case TreeFormat::Dot: text = emit::Dot(d, trees); break;
    case TreeFormat::Json: text = emit::PlanJson(d, planned.results); break;
  }
  if (options.output.empty()) {
    context.out << text;
  } else {
    std::string error;
    if (!writeFileAtomically(options.output, text, error)) {
      context.err << "btgc plan: error: " << error << "\n";
      return static_cast<int>(ExitCode::InputErrors);
    }
  }
  if (options.stats)
    for (const plan::PlanResult& r : planned.results) printStats(d, r, context);

  std::size_t unsolved = 0;
  if (format == TreeFormat::Json) {
    for (const plan::PlanResult& r : planned.results)
      for (const plan::TaskPlan& t : r.tasks) unsolved += !t.tree;
    if (unsolved)
      context.err << "btgc plan: " << unsolved << " task(s) without a tree; each has a "
                  << "\"context\" in the JSON saying why\n";
  } else {
    unsolved = reportUnsolved(planned, context);
  }
  if (unsolved) return static_cast<int>(ExitCode::GroundingIncomplete);

  if (options.simulate) {
    std::size_t failures = 0;
    for (const plan::PlanResult& r : planned.results) failures += simulate(d, r, options.stats, context);
    if (failures) return static_cast<int>(ExitCode::TaskFailed);
  }
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace btgc::driver
