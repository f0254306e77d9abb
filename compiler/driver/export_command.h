// `btgc export FILE --pddl|--xml|--dot|--json -o DIR`: files for other tools, written atomically.
//   --pddl  DIR/domain.pddl and one problem per task (DIR/<TaskSet>-<task>.pddl)
//   --xml   DIR/<TaskSet>.xml: BehaviorTree.CPP v4, one <BehaviorTree> per planned task
//   --dot   DIR/<TaskSet>.dot      --json  DIR/<TaskSet>.json
// Trees are planned as `btgc plan` plans them; a task without one is explained on stderr and the
// command exits 3 after writing everything else.
#pragma once

#include <string>

#include "compiler/driver/plan_command.h"

namespace btgc::driver {

struct ExportCommandOptions {
  std::string file;
  std::string output_dir;  // -o DIR
  bool pddl = false, xml = false, dot = false, json = false;
  TaskSelection selection;  // narrows the planned trees (PDDL always has every task)
  plan::SearchMode search = plan::SearchMode::Ucs;
  plan::TreeScope tree = plan::TreeScope::Explored;
  CompileOptions compile;
};

int RunExport(const ExportCommandOptions& options, DriverContext& context);

}  // namespace btgc::driver
