// Lint: static checks of action models on a checked Domain (design §2). Warnings only.
//
// Where each warning is found: W001–W009 are computed here from the Domain alone. W010 (a bare
// number where a unit is expected) needs the source, which the SI values of the model no longer
// show, so Check() records those numbers in Domain::bare_numbers and Lint() reports them. Check()
// itself reports errors only: `btgc check` shows errors, `btgc lint` errors and warnings.
//
// "Unused" warnings (W005 unused predicate, W006 unused policy template) are reported only for
// declarations in the root file (files[0]): an imported file is a library, and a library's
// unused declarations are not the importer's problem. They are marked Diagnostic::unnecessary.
//
// Suppression: `// btg-allow(W0xx, ...)` silences those codes for diagnostics that start on the
// comment's own line or the next one (this needs LintOptions::sources); LintOptions::allowed
// silences codes everywhere.
#pragma once

#include <set>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/source.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"

namespace btgc {

struct LintOptions {
  std::set<DiagnosticKind> allowed;  // --allow=W003: never reported
  // The compilation's sources, to map `// btg-allow(...)` comments to lines. Without it only
  // `allowed` applies.
  const SourceMap* sources = nullptr;
};

// `files` supplies the `// btg-allow(...)` suppressions.
void Lint(const model::Domain& domain, const std::vector<ast::File>& files,
          const LintOptions& options, DiagnosticSink& diagnostics);

}  // namespace btgc
