// The server's state and its dispatch: lifecycle, documents, analyses, cancellation.
#include <deque>
#include <map>
#include <set>

#include "compiler/lsp/features.h"
#include "compiler/lsp/lsp.h"

namespace btgc::lsp {
namespace {

constexpr int kParseError = -32700, kInvalidRequest = -32600, kMethodNotFound = -32601,
              kInternalError = -32603, kServerNotInitialized = -32002,
              kRequestCancelled = -32800, kContentModified = -32801;

json capabilities() {
  return {
      {"positionEncoding", "utf-16"},
      {"textDocumentSync",
       {{"openClose", true}, {"change", 2 /* incremental */}, {"save", {{"includeText", false}}}}},
      {"hoverProvider", true},
      {"definitionProvider", true},
      {"referencesProvider", true},
      {"renameProvider", {{"prepareProvider", true}}},
      {"documentSymbolProvider", true},
      {"workspaceSymbolProvider", true},
      {"completionProvider", {{"triggerCharacters", {".", "(", ",", ":"}}}},
      {"codeActionProvider", {{"codeActionKinds", {"quickfix"}}}},
      {"documentFormattingProvider", true},
      {"documentRangeFormattingProvider", true},
  };
}

bool sameId(const json& a, const json& b) { return a == b; }

}  // namespace

class Session::Impl {
 public:
  explicit Impl(const ServerOptions& options) : options_(options), overlay_(&disk_) {}

  std::vector<json> receive(std::deque<json> batch) {
    out_.clear();
    while (!batch.empty()) {
      json message = std::move(batch.front());
      batch.pop_front();
      handle(message, batch);
    }
    return std::move(out_);
  }

  std::vector<json> idle() {
    out_.clear();
    if (exited_) return {};
    for (const std::string& uri : std::set<std::string>(dirty_)) analyse(uri);
    for (const std::string& uri : unpublished_) {
      auto it = documents_.find(uri);
      if (it == documents_.end()) continue;
      out_.push_back(notification("textDocument/publishDiagnostics",
                                  {{"uri", uri},
                                   {"version", it->second.version},
                                   {"diagnostics", diagnosticsOf(context(uri))}}));
    }
    unpublished_.clear();
    publishImportedFiles();
    return std::move(out_);
  }

  bool hasPendingDiagnostics() const { return !exited_ && (!dirty_.empty() || !unpublished_.empty()); }
  int exitCode() const { return exited_ ? (shutdown_ ? 0 : 1) : -1; }

 private:
  static json notification(const std::string& method, json params) {
    return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
  }
  void respond(const json& id, json result) {
    out_.push_back({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
  }
  void fail(const json& id, int code, const std::string& message) {
    out_.push_back({{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
  }

  void handle(const json& message, const std::deque<json>& queued) {
    if (!message.is_object()) {
      fail(nullptr, kParseError, message.is_string() ? message.get<std::string>() : "not a JSON-RPC message");
      return;
    }
    const bool has_id = message.contains("id");
    if (!message.contains("method")) return;  // a response to a request we never send
    const std::string method = message.value("method", "");
    const json params = message.value("params", json::object());
    if (!has_id) {
      try {
        notify(method, params);
      } catch (const std::exception& e) {
        // A malformed notification cannot be answered; it must not take the server down.
      }
      return;
    }
    const json id = message.at("id");
    if (exited_) return;
    if (!initialized_ && method != "initialize") {
      fail(id, kServerNotInitialized, "the server is not initialized yet");
      return;
    }
    if (shutdown_) {
      fail(id, kInvalidRequest, "the server is shutting down");
      return;
    }
    for (const json& later : queued) {
      if (later.is_object() && later.value("method", "") == "$/cancelRequest" &&
          later.contains("params") && sameId(later["params"].value("id", json()), id)) {
        fail(id, kRequestCancelled, "cancelled");
        return;
      }
    }
    if (params.contains("textDocument") && params["textDocument"].contains("uri") &&
        method != "textDocument/formatting" && method != "textDocument/rangeFormatting") {
      const json& uri = params["textDocument"]["uri"];
      for (const json& later : queued)
        if (later.is_object() && later.value("method", "") == "textDocument/didChange" &&
            later.contains("params") && later["params"]["textDocument"].value("uri", json()) == uri) {
          fail(id, kContentModified, "the document changed after this request");
          return;
        }
    }
    try {
      respond(id, request(method, params));
    } catch (const RequestError& e) {
      fail(id, e.code, e.message);
    } catch (const json::exception& e) {
      fail(id, kInvalidParams, std::string("invalid params: ") + e.what());
    } catch (const std::exception& e) {
      fail(id, kInternalError, std::string("internal error in btgc: ") + e.what());
    }
  }

  json request(const std::string& method, const json& params) {
    if (method == "initialize") {
      initialized_ = true;
      return {{"capabilities", capabilities()},
              {"serverInfo", {{"name", "btgc"}, {"version", "0.1.0"}}}};
    }
    if (method == "shutdown") {
      shutdown_ = true;
      return nullptr;
    }
    if (method == "workspace/symbol") {
      json out = json::array();
      const std::string query = params.value("query", "");
      for (const auto& [uri, document] : documents_) workspaceSymbols(context(uri), query, out);
      return out;
    }
    static const std::set<std::string> kDocumentMethods = {
        "textDocument/hover", "textDocument/definition", "textDocument/references",
        "textDocument/prepareRename", "textDocument/rename", "textDocument/documentSymbol",
        "textDocument/completion", "textDocument/codeAction", "textDocument/formatting",
        "textDocument/rangeFormatting"};
    if (!kDocumentMethods.count(method)) throw RequestError{kMethodNotFound, "unknown method " + method};
    const std::string uri = params.at("textDocument").at("uri").get<std::string>();
    if (!documents_.count(uri)) throw RequestError{kInvalidParams, "document not open: " + uri};
    const FeatureContext cx = context(uri);
    if (method == "textDocument/hover") return hover(cx, params);
    if (method == "textDocument/definition") return definition(cx, params);
    if (method == "textDocument/references") return references(cx, params);
    if (method == "textDocument/prepareRename") return prepareRename(cx, params);
    if (method == "textDocument/rename") return rename(cx, params);
    if (method == "textDocument/documentSymbol") return documentSymbols(cx);
    if (method == "textDocument/completion") return completion(cx, params);
    if (method == "textDocument/codeAction") return codeActions(cx, params);
    if (method == "textDocument/formatting") return formatting(cx, params, false);
    if (method == "textDocument/rangeFormatting") return formatting(cx, params, true);
    throw RequestError{kMethodNotFound, "unknown method " + method};
  }

  void notify(const std::string& method, const json& params) {
    if (method == "exit") {
      exited_ = true;
      return;
    }
    if (!initialized_) return;
    if (method == "textDocument/didOpen") {
      const json& item = params.at("textDocument");
      Document document;
      document.uri = item.at("uri").get<std::string>();
      document.path = overlay_.normalize(pathFromUri(document.uri));
      document.version = item.value("version", 0);
      document.text = item.at("text").get<std::string>();
      documents_[document.uri] = document;
      changed(document.uri);
    } else if (method == "textDocument/didChange") {
      const std::string uri = params.at("textDocument").at("uri").get<std::string>();
      auto it = documents_.find(uri);
      if (it == documents_.end()) return;
      Document& document = it->second;
      for (const json& change : params.at("contentChanges")) {
        const std::string text = change.at("text").get<std::string>();
        if (!change.contains("range")) {
          document.text = text;
          continue;
        }
        const json& range = change.at("range");
        auto position = [](const json& p) {
          return Position{p.at("line").get<std::uint32_t>(), p.at("character").get<std::uint32_t>()};
        };
        document.replace(position(range.at("start")), position(range.at("end")), text);
      }
      document.version = params["textDocument"].value("version", document.version + 1);
      changed(uri);
    } else if (method == "textDocument/didClose") {
      const std::string uri = params.at("textDocument").at("uri").get<std::string>();
      auto it = documents_.find(uri);
      if (it == documents_.end()) return;
      overlay_.erase(it->second.path);
      documents_.erase(it);
      analyses_.erase(uri);
      parse_caches_.erase(uri);
      dirty_.erase(uri);
      unpublished_.erase(uri);
      out_.push_back(notification("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}}));
      for (const auto& [other, document] : documents_) dirty_.insert(other);  // it may be imported
    } else if (method == "textDocument/didSave") {
      // The overlay already holds the text; a save changes nothing the compiler sees.
    } else if (method == "workspace/didChangeWatchedFiles") {
      // A file changed on disk (an import edited elsewhere, a git checkout): analyse again.
      for (const auto& [uri, document] : documents_) dirty_.insert(uri);
    }
  }

  // A document changed (or opened): it is analysed again, and so is every open document whose
  // last analysis read it, or missed an import (which may be this file, just opened).
  void changed(const std::string& uri) {
    const Document& document = documents_.at(uri);
    overlay_.set(document.path, document.text);
    dirty_.insert(uri);
    for (const auto& [other, analysis] : analyses_) {
      if (other == uri || !documents_.count(other)) continue;
      bool affected = analysis->sources.find(document.path) != kNoFile;
      for (const Diagnostic& d : analysis->diagnostics)
        affected = affected || d.kind == DiagnosticKind::ImportNotFound;
      if (affected) dirty_.insert(other);
    }
  }

  void analyse(const std::string& uri) {
    const Document& document = documents_.at(uri);
    std::unique_ptr<ParseCache>& cache = parse_caches_[uri];
    if (!cache) cache = std::make_unique<ParseCache>();
    analyses_[uri] = Analyze(document.path, document.version, overlay_, options_.check, cache.get());
    dirty_.erase(uri);
    unpublished_.insert(uri);
  }

  FeatureContext context(const std::string& uri) {
    if (dirty_.count(uri) || !analyses_.count(uri)) analyse(uri);
    return contextWithout(uri);
  }
  // The context of the last analysis, whether or not the document changed since.
  FeatureContext contextWithout(const std::string& uri) {
    return FeatureContext{*analyses_.at(uri), documents_.at(uri), [this](const std::string& path) {
                            for (const auto& [u, d] : documents_)
                              if (d.path == path) return u;
                            return uriFromPath(path);
                          }};
  }

  // Diagnostics located in imported files that are not open (a broken import, a library with an
  // error) are published under those files' URIs, from the first analysis that loaded them; open
  // files publish their own. Cleared when no analysis has them any more.
  void publishImportedFiles() {
    std::map<std::string, json> now;
    std::set<std::string> open_paths;
    for (const auto& [uri, document] : documents_) open_paths.insert(document.path);
    for (const auto& [uri, analysis] : analyses_) {
      if (!documents_.count(uri)) continue;
      const FeatureContext cx = contextWithout(uri);
      for (FileId file = 0; file < analysis->sources.size(); ++file) {
        const std::string& path = analysis->sources.file(file).path();
        if (file == analysis->root || open_paths.count(path)) continue;
        json diagnostics = diagnosticsOf(cx, file);
        const std::string file_uri = uriFromPath(path);
        if (!diagnostics.empty() && !now.count(file_uri)) now[file_uri] = std::move(diagnostics);
      }
    }
    for (const auto& [uri, diagnostics] : now)
      if (!imported_published_.count(uri) || imported_published_[uri] != diagnostics)
        out_.push_back(notification("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", diagnostics}}));
    for (const auto& [uri, diagnostics] : imported_published_)
      if (!now.count(uri) && !open_paths.count(pathFromUri(uri)))
        out_.push_back(notification("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}}));
    imported_published_ = std::move(now);
  }

  ServerOptions options_;
  std::map<std::string, json> imported_published_;  // uri -> what was last published for it
  RealFileSystem disk_;
  OverlayFileSystem overlay_;
  std::map<std::string, Document> documents_;
  std::map<std::string, std::unique_ptr<Analysis>> analyses_;
  std::map<std::string, std::unique_ptr<ParseCache>> parse_caches_;  // per document: see Analyze()
  std::set<std::string> dirty_;        // changed since their last analysis
  std::set<std::string> unpublished_;  // analysed; diagnostics not sent yet
  bool initialized_ = false, shutdown_ = false, exited_ = false;
  std::vector<json> out_;
};

// ---------- the public face: JSON texts in and out

namespace {
std::vector<std::string> dumpAll(const std::vector<json>& messages) {
  std::vector<std::string> out;
  for (const json& m : messages) out.push_back(m.dump(-1, ' ', false, json::error_handler_t::replace));
  return out;
}
}  // namespace

Session::Session(const ServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Session::~Session() = default;

std::vector<std::string> Session::receive(const std::vector<std::string>& batch) {
  std::deque<json> messages;
  for (const std::string& text : batch) {
    json parsed = json::parse(text, nullptr, /*allow_exceptions=*/false);
    messages.push_back(parsed.is_discarded() ? json("invalid JSON") : std::move(parsed));
  }
  return dumpAll(impl_->receive(std::move(messages)));
}

std::vector<std::string> Session::idle() { return dumpAll(impl_->idle()); }
bool Session::hasPendingDiagnostics() const { return impl_->hasPendingDiagnostics(); }
int Session::exitCode() const { return impl_->exitCode(); }

}  // namespace btgc::lsp
