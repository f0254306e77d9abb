// `btgc plan FILE`: a behavior tree for each selected task from the declared action models.
// Trees go to stdout or -o OUT (written atomically) as text, BT.CPP XML, DOT or JSON. A task
// without a tree gets its planning context (why not) on stderr, or in the JSON document, and the
// command exits 3. `--simulate` also ticks every tree with the BT executor against the symbolic
// model from the initial state and exits 4 if one does not reach its goal.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/driver/driver_context.h"
#include "compiler/model/domain.h"
#include "compiler/plan/plan.h"

namespace btgc::driver {

enum class TreeFormat { Auto, Text, Xml, Dot, Json };  // Auto: from -o's extension, else text

// Which tasks a command plans: every task of every task set unless narrowed.
struct TaskSelection {
  std::string task_set;            // --tasks SET
  std::vector<std::string> tasks;  // --task T (repeatable); empty: all
};

struct PlanCommandOptions {
  std::string file;
  TaskSelection selection;
  bool all = false;  // --all: every task (the default; stated for scripts that want to be explicit)
  plan::SearchMode search = plan::SearchMode::Ucs;
  double weight = 2.0;
  plan::TreeScope tree = plan::TreeScope::Explored;
  TreeFormat format = TreeFormat::Auto;
  std::string output;                // -o OUT
  std::size_t max_expansions = 0;
  bool simulate = false;
  bool stats = false;
  CompileOptions compile;
};

int RunPlan(const PlanCommandOptions& options, DriverContext& context);

// What `plan` and `export` share: check the file, resolve the selection, plan it (unless
// `plan_tasks` is false: then only the checked domain is returned).
struct PlannedFile {
  std::shared_ptr<const model::Domain> domain;
  std::vector<plan::PlanResult> results;  // one per selected task set
  int exit_code = 0;                      // non-zero: stop (diagnostics or usage already printed)
};
PlannedFile planFile(const std::string& file, const TaskSelection& selection,
                     const plan::PlanOptions& options, const CompileOptions& compile,
                     const std::string& command, DriverContext& context, bool plan_tasks = true);

// Prints the planning context of every unsolved task to stderr; returns how many there were.
std::size_t reportUnsolved(const PlannedFile& planned, DriverContext& context);

}  // namespace btgc::driver
