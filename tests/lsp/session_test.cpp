// Golden language-server sessions: `NAME.session` is a scripted session (what the editor
// sends), `NAME.expected` what the server must send back. In a .session file:
//
//   // a comment                     ignored (so are blank lines)
//   {"id": 1, "method": ...}         one message (may span lines; "jsonrpc" is added)
//   [{...}, {...}]                   messages that arrive together: later ones are still queued
//                                    while earlier ones are handled ($/cancelRequest, staleness)
//   idle                             the debounce time passes: diagnostics are published
//
// `${root}` stands for the source tree and `"${text:PATH}"` for the JSON string of a file's
// contents (PATH relative to the source tree). The expected output lists, after a `>>>` line per
// step, each message the server sent, as one line of JSON with the source tree shown as ${root}.
//
//   btgc_lsp_session_test FILE.session            compare
//   BTGC_UPDATE=1 btgc_lsp_session_test FILE...   rewrite FILE.expected (review with git diff)
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compiler/lsp/lsp.h"

namespace {

using json = nlohmann::json;

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

std::string expand(std::string text, const std::string& root) {
  const std::string open = "\"${text:";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at)) {
    std::size_t close = text.find("}\"", at);
    if (close == std::string::npos) throw std::runtime_error("unterminated ${text:...}");
    std::string path = text.substr(at + open.size(), close - at - open.size());
    std::string replacement = json(readFile(root + "/" + path)).dump();
    text.replace(at, close + 2 - at, replacement);
    at += replacement.size();
  }
  replaceAll(text, "${root}", root);
  return text;
}

json withVersion(json message) {
  if (message.is_object()) message["jsonrpc"] = "2.0";
  return message;
}

std::string runSession(const std::string& script, const std::string& root) {
  btgc::lsp::ServerOptions options;
  options.check.import_paths = {root + "/stdlib"};
  btgc::lsp::Session session(options);
  std::ostringstream out;
  auto record = [&](const std::string& step, const std::vector<std::string>& messages) {
    out << ">>> " << step << "\n";
    for (std::string m : messages) {
      replaceAll(m, root, "${root}");
      out << m << "\n";
    }
  };

  std::istringstream lines(script);
  std::string line, pending;
  while (std::getline(lines, line)) {
    std::size_t first = line.find_first_not_of(" \t");
    if (pending.empty()) {
      if (first == std::string::npos || line.compare(first, 2, "//") == 0) continue;
      if (line.substr(first) == "idle") {
        record("idle", session.idle());
        continue;
      }
    }
    pending += line + "\n";
    json parsed = json::parse(expand(pending, root), nullptr, false);
    if (parsed.is_discarded()) continue;  // the message goes on on the next line
    std::vector<std::string> batch;
    std::string step;
    for (const json& m : parsed.is_array() ? parsed : json::array({parsed})) {
      batch.push_back(withVersion(m).dump());
      step += (step.empty() ? "" : " + ") + m.value("method", std::string("response"));
      if (m.contains("id")) step += " #" + m["id"].dump();
    }
    record(step, session.receive(batch));
    pending.clear();
  }
  if (!pending.empty()) throw std::runtime_error("the last message is not valid JSON:\n" + pending);
  if (session.hasPendingDiagnostics()) record("idle (end of session)", session.idle());
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string root = BTGC_SOURCE_ROOT;
  const bool update = std::getenv("BTGC_UPDATE") != nullptr;
  int failures = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string path = argv[i];
    const std::string expected_path = path.substr(0, path.rfind('.')) + ".expected";
    try {
      std::string actual = runSession(readFile(path), root);
      if (update) {
        std::ofstream(expected_path, std::ios::binary) << actual;
        std::cout << "updated " << expected_path << "\n";
        continue;
      }
      std::string expected = readFile(expected_path);
      if (actual == expected) continue;
      ++failures;
      std::cerr << path << ": the server's messages differ from " << expected_path << "\n";
      std::istringstream a(actual), e(expected);
      std::string la, le;
      for (int n = 1;; ++n) {
        la.clear();
        le.clear();
        const bool more_expected = static_cast<bool>(std::getline(e, le));
        const bool more_actual = static_cast<bool>(std::getline(a, la));
        if (!more_expected && !more_actual) break;
        if (la == le) continue;
        std::cerr << "first difference at line " << n << ":\n  expected: " << le
                  << "\n  actual:   " << la << "\n(BTGC_UPDATE=1 rewrites the expectation)\n";
        break;
      }
    } catch (const std::exception& e) {
      ++failures;
      std::cerr << path << ": " << e.what() << "\n";
    }
  }
  return failures == 0 ? 0 : 1;
}
