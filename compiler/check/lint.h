// Lint: static checks of action models on a checked Domain (design §2). Warnings only.
#pragma once

#include <set>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"

namespace btgc {

struct LintOptions {
  std::set<DiagnosticKind> allowed;  // --allow=W003: never reported
};

// `files` supplies the `// btg-allow(...)` suppressions.
void Lint(const model::Domain& domain, const std::vector<ast::File>& files,
          const LintOptions& options, DiagnosticSink& diagnostics);

}  // namespace btgc
