// The requests a Session answers from an Analysis: one function per LSP method, JSON in (the
// request's params), JSON out (its result). Internal to compiler/lsp.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compiler/fmt/fmt.h"
#include "compiler/lsp/analysis.h"
#include "compiler/lsp/document.h"

namespace btgc::lsp {

using json = nlohmann::json;

// A request's failure, sent back as a JSON-RPC error.
struct RequestError {
  int code;
  std::string message;
};
inline constexpr int kInvalidParams = -32602;
inline constexpr int kRequestFailed = -32803;

struct FeatureContext {
  FeatureContext(const Analysis& a, const Document& d, std::function<std::string(const std::string&)> uris)
      : analysis(a), document(d), uri_of_path(std::move(uris)) {}

  const Analysis& analysis;
  const Document& document;
  std::function<std::string(const std::string& path)> uri_of_path;

  json range(Span span) const;     // an LSP Range of a span in any file of the analysis
  json location(Span span) const;  // an LSP Location
  std::uint32_t offset(const json& position) const;  // in the document
  json range(std::uint32_t begin, std::uint32_t end) const;  // offsets in the document

 private:
  // Line starts, computed once per file and request (a publication converts every diagnostic).
  const LineMap& linesOf(FileId file) const;
  const LineMap& documentLines() const;
  mutable std::map<FileId, std::shared_ptr<LineMap>> line_maps_;
  mutable std::shared_ptr<LineMap> document_lines_;
};

// The diagnostics located in `file` (by default the document's own), as publishDiagnostics
// wants them.
json diagnosticsOf(const FeatureContext& context, FileId file = kNoFile);

json hover(const FeatureContext& context, const json& params);
json definition(const FeatureContext& context, const json& params);
json references(const FeatureContext& context, const json& params);
json prepareRename(const FeatureContext& context, const json& params);
json rename(const FeatureContext& context, const json& params);
json documentSymbols(const FeatureContext& context);
// Appends the global declarations of the analysis matching `query` (case-insensitive substring).
void workspaceSymbols(const FeatureContext& context, const std::string& query, json& out);
json completion(const FeatureContext& context, const json& params);
json codeActions(const FeatureContext& context, const json& params);
json formatting(const FeatureContext& context, const json& params, bool range_only);

}  // namespace btgc::lsp
