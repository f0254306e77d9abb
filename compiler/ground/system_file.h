// The grounded system on disk (DIR/system.json) — what `btgc run --system` executes — and the
// grounded .btg source that goes next to it.
//
// system.json:
//   {"format": "btgc-grounded-system", "version": 1,
//    "domain": "blocks", "source": "blocks_holes.btg",   // the grounded .btg, relative to DIR
//    "complete": true, "consistent": true, "seed": 1,
//    "conditions": ["Clear(s: surface)", ...],          // C: the predicates the actions use
//    "actions": [{"name": "Pick", "status": "verified",
//                 "params": [{"name": "r", "type": "arm"}, ...],
//                 "pre": ["HandEmpty(r)", ...], "add": [...], "del": [...],
//                 "policy": "top_grasp", "hyperparameters": {"approach": 0.1, "yaw": 0},
//                 "trials": {"total": 12, "applicable": 10, "consistent": 10, ...}}, ...],
//    "tasks": [{"task_set": "Blocks", "task": "easy", "planned": true,
//               "plan": ["Pick(panda, a, table)", ...], "tree": "trees/Blocks_easy.xml"}, ...]}
// Hyperparameters are SI values keyed by the template's parameter names.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/file_system.h"
#include "compiler/base/source.h"
#include "compiler/ground/ground.h"

namespace btgc::ground {

struct SystemPaths {
  std::string source;                      // the grounded .btg, relative to the system file
  std::map<std::string, std::string> trees;  // "Blocks/easy" -> "trees/Blocks_easy.xml"
};

std::string systemJson(const GroundResult& result, const GroundOptions& options,
                       const SystemPaths& paths);

// What `btgc run --system` needs from the file: the grounded source and, per action, the
// template and hyperparameters grounding chose.
struct SystemFile {
  std::string source;  // as written in the file (relative to the file's directory)
  struct Choice {
    std::string policy;
    std::map<std::string, double> hyperparameters;
  };
  std::map<std::string, Choice> actions;  // by action name; verified actions only
  struct TaskTree {
    std::string task_set, task, tree;  // tree: as written (relative to the file's directory)
  };
  std::vector<TaskTree> trees;  // planned tasks only
  bool complete = false;
  // The tree of `task` (in `task_set`, or in the one set that has such a task); nullopt when
  // grounding planned no tree for it or the name is ambiguous.
  std::optional<std::string> tree(const std::string& task_set, const std::string& task) const;
};
std::optional<SystemFile> readSystem(const std::string& text, std::string* error);

// The grounded .btg: the root file's text with each action declaration replaced by its
// grounded model (unverified actions commented out with the reason), the derived actions
// appended, and imports relative to the root's folder rewritten relative to `output_dir`.
struct GroundedSourceInput {
  const SourceFile* root = nullptr;      // the input's root file
  const ast::File* root_ast = nullptr;   // its AST (for the import spans)
  std::string root_dir;                  // the root file's folder (absolute)
  std::string output_dir;                // where the grounded file goes (absolute)
  const FileSystem* fs = nullptr;        // to tell which imports are relative to the root
};
std::string groundedSource(const GroundResult& result, const GroundedSourceInput& input);

}  // namespace btgc::ground
