#include "compiler/lsp/analysis.h"

#include "compiler/check/lint.h"

namespace btgc::lsp {

std::string Analysis::textOf(Span span) const {
  if (!span.valid() || span.file >= sources.size()) return "";
  const std::string& text = sources.file(span.file).text();
  if (span.begin > span.end || span.end > text.size()) return "";
  return text.substr(span.begin, span.end - span.begin);
}

std::unique_ptr<Analysis> Analyze(const std::string& path, std::int64_t version,
                                  const FileSystem& fs, const CheckOptions& options,
                                  ParseCache* cache) {
  auto analysis = std::make_unique<Analysis>();
  analysis->path = path;
  analysis->version = version;
  DiagnosticSink diagnostics;
  CheckOptions check = options;
  check.parse_cache = cache;
  CheckResult result = Check(path, fs, analysis->sources, check, diagnostics);
  if (cache) cache->dropUnused();
  if (result.domain) {
    LintOptions lint;
    lint.sources = &analysis->sources;
    Lint(*result.domain, result.files, lint, diagnostics);
  }
  analysis->checked = result.domain != nullptr;
  analysis->files = std::move(result.files);
  analysis->root = analysis->files.empty() ? analysis->sources.find(fs.normalize(path))
                                           : analysis->files.front().file;
  diagnostics.sortByLocation();
  analysis->diagnostics.assign(diagnostics.diagnostics().begin(), diagnostics.diagnostics().end());
  analysis->index = SymbolIndex(analysis->files, analysis->sources);
  return analysis;
}

}  // namespace btgc::lsp
