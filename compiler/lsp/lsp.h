// The language server (`btgc lsp`): LSP over stdio, on the same in-process front end as the
// driver (Check() and Lint() through an OverlayFileSystem holding the editor's unsaved texts).
//
// A Session is the server without the transport: messages in, messages out, in order. The stdio
// loop (RunServer) feeds it from a reader thread and publishes diagnostics once the editor has
// been quiet for `debounce`; the golden tests (tests/lsp) drive a Session directly.
#pragma once

#include <chrono>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "compiler/check/check.h"

namespace btgc::lsp {

struct ServerOptions {
  CheckOptions check;  // the import search path (stdlib) and file size limit, from the driver
  std::chrono::milliseconds debounce{30};  // quiet time after an edit before diagnostics
};

class Session {
 public:
  explicit Session(const ServerOptions& options);
  ~Session();

  // Handles messages that arrived together (JSON texts), in order, and returns what the server
  // sends back (JSON texts). Later messages of a batch are what an earlier request sees as still
  // queued: a `$/cancelRequest` for it cancels it, a change to its document makes it stale.
  std::vector<std::string> receive(const std::vector<std::string>& batch);
  // The debounce time has passed with no message: analyse changed documents, publish diagnostics.
  std::vector<std::string> idle();
  bool hasPendingDiagnostics() const;
  // After `exit`: the process exit code (0 when `shutdown` came first), else -1.
  int exitCode() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Serves LSP on `in`/`out` (Content-Length framed JSON-RPC) until `exit` or the end of `in`.
// Returns the process exit code.
int RunServer(std::istream& in, std::ostream& out, const ServerOptions& options);

}  // namespace btgc::lsp
