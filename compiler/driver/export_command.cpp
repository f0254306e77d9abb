#include "compiler/driver/export_command.h"

#include <ostream>

#include "compiler/base/atomic_file.h"
#include "compiler/emit/emit.h"

namespace btgc::driver {

namespace {

class OutputDir {
 public:
  OutputDir(std::string dir, DriverContext& context) : dir_(std::move(dir)), context_(context) {}

  bool create() {
    std::string error;
    if (createDirectories(dir_, error)) return true;
    context_.err << "btgc export: error: " << error << "\n";
    return false;
  }
  bool write(const std::string& name, const std::string& text) {
    std::string error;
    if (writeFileAtomically(dir_ + "/" + name, text, error)) return true;
    context_.err << "btgc export: error: " << error << "\n";
    return false;
  }

 private:
  std::string dir_;
  DriverContext& context_;
};

}  // namespace

int RunExport(const ExportCommandOptions& options, DriverContext& context) {
  if (!options.pddl && !options.xml && !options.dot && !options.json)
    return context.usageError("export", "say what to export: --pddl, --xml, --dot and/or --json");
  bool trees = options.xml || options.dot || options.json;
  plan::PlanOptions plan_options;
  plan_options.search.mode = options.search;
  plan_options.tree.scope = options.tree;
  // PDDL alone needs no planning: then the file is only checked.
  PlannedFile planned = planFile(options.file, options.selection, plan_options, options.compile,
                                 "export", context, /*plan_tasks=*/trees);
  if (planned.exit_code != 0) return planned.exit_code;
  const model::Domain& d = *planned.domain;

  OutputDir out(options.output_dir, context);
  if (!out.create()) return static_cast<int>(ExitCode::InputErrors);
  bool ok = true;
  if (options.pddl) {
    emit::PddlFiles files = emit::Pddl(d);
    ok &= out.write("domain.pddl", files.domain);
    for (const auto& [name, text] : files.problems) ok &= out.write(name, text);
    for (const std::string& note : files.skipped) context.err << "btgc export: note: " << note << "\n";
  }
  if (trees) {
    for (const plan::PlanResult& r : planned.results) {
      std::vector<model::BehaviorTree> set_trees;
      for (const plan::TaskPlan& t : r.tasks)
        if (t.tree) set_trees.push_back(*t.tree);
      std::string base = d.nameOf(d.task_sets[r.task_set].name);
      if (options.xml) ok &= out.write(base + ".xml", emit::BtcppXml(d, set_trees));
      if (options.dot) ok &= out.write(base + ".dot", emit::Dot(d, set_trees));
      if (options.json) ok &= out.write(base + ".json", emit::PlanJson(d, {r}));
    }
  }
  if (!ok) return static_cast<int>(ExitCode::InputErrors);
  if (trees && reportUnsolved(planned, context) > 0)
    return static_cast<int>(ExitCode::GroundingIncomplete);
  return static_cast<int>(ExitCode::Ok);
}

}  // namespace btgc::driver
