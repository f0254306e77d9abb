// Check(): load the files, then run the passes over all of them at once. Every pass reports what
// it can and leaves error markers (kErrorType, unresolved literals dropped) so that the passes
// after it stay quiet about the same mistake.
#include "compiler/check/check.h"

#include <filesystem>

#include "compiler/check/check_context.h"
#include "compiler/check/load.h"

namespace btgc {

CheckResult Check(const std::string& root, const FileSystem& fs, SourceMap& sources,
                  const CheckOptions& options, DiagnosticSink& diagnostics) {
  const std::size_t errors_before = diagnostics.errorCount();
  check::LoadedFiles loaded = check::loadFiles(root, fs, sources, options, diagnostics);
  CheckResult result;
  result.files = std::move(loaded.files);
  if (result.files.empty()) return result;  // the root could not be read

  std::vector<const ast::File*> in_order;
  for (std::size_t i : loaded.dependency_order) in_order.push_back(&result.files[i]);

  model::Domain domain;
  const ast::File& root_file = result.files.front();
  domain.name = domain.symbols.intern(
      root_file.domain ? root_file.domain->text
                       : std::filesystem::path(sources.file(root_file.file).path()).stem().string());

  check::CheckContext ctx(sources, fs, options, diagnostics, domain);
  check::declareNames(ctx, in_order);
  check::checkTypes(ctx);
  check::checkSensesPrimitivesPredicates(ctx);
  check::checkPolicies(ctx);
  check::checkScenes(ctx);
  check::checkTaskSetObjects(ctx);   // objects first: actions may name them as constants
  check::checkActions(ctx);
  check::checkTaskSetLiterals(ctx);

  if (diagnostics.errorCount() == errors_before)
    result.domain = std::make_shared<const model::Domain>(std::move(domain));
  return result;
}

}  // namespace btgc
