// Random edits through the language server: thousands of seeded edits (insertions of tokens,
// brackets, quotes, comment markers, 2-, 3- and 4-byte UTF-8, deletions, whole-text
// replacements) applied to the examples as incremental didChange messages, with requests of
// every kind at random positions in between. The server must answer every request (no internal
// error), publish diagnostics for the latest version, and keep its text in sync with the
// editor's: every so often its diagnostics must equal those of a fresh session opened on the
// text the editor has.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compiler/lsp/document.h"
#include "compiler/lsp/lsp.h"

// After the project's headers: doctest's main includes <signal.h>, whose si_value macro breaks
// compiler/model/domain.h.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

namespace {

using json = nlohmann::json;
using btgc::lsp::LineMap;
using btgc::lsp::Position;

json position(const std::string& text, std::size_t offset) {
  Position p = LineMap(text).positionOf(static_cast<std::uint32_t>(offset));
  return {{"line", p.line}, {"character", p.character}};
}

// Offsets on UTF-8 sequence boundaries only: an LSP client cannot address the middle of one.
std::size_t boundary(const std::string& text, std::size_t offset) {
  while (offset > 0 && offset < text.size() && (static_cast<unsigned char>(text[offset]) & 0xC0) == 0x80)
    --offset;
  return offset;
}

struct Fuzzer {
  explicit Fuzzer(unsigned seed) : random(seed) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random); }

  std::string insertion() {
    static const char* const kPieces[] = {
        "(", ")", "{", "}", ";", ",", ":", ".", "?", "_", "|", "-", "->", "=", "[", "]",
        "\"", "//", "/*", "*/", "\n", " ", "not ", "pre: ", "add: ", "del: ", "On(x, s)",
        "Holding(r, x)", "action A(r: arm) {", "policy p(r: arm) { open(r); }", "task t: goal ",
        "init: ", "4cm", "90deg", "1e", "0.", "import \"std/manipulation.btg\";", "import \"x",
        "type t : t;", "é", "\xF0\x9D\x84\x9E", "\xE2\x82\xAC", "\t", "keypoints(", "sense "};
    if (below(8) == 0) {  // a random identifier
      std::string id(1 + below(8), 'a');
      for (char& c : id) c = static_cast<char>('a' + below(26));
      return id;
    }
    return kPieces[below(sizeof kPieces / sizeof *kPieces)];
  }

  std::mt19937 random;
};

std::vector<std::string> examples() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(BTGC_SOURCE_ROOT) + "/examples"))
    if (entry.path().extension() == ".btg") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Resident memory in MiB (Linux), to see that a long session does not grow.
double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096.0 / (1024.0 * 1024.0);
}

btgc::lsp::ServerOptions options() {
  btgc::lsp::ServerOptions o;
  o.check.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  return o;
}

std::vector<json> parseAll(const std::vector<std::string>& messages) {
  std::vector<json> out;
  for (const std::string& m : messages) out.push_back(json::parse(m));
  return out;
}

json initialize(btgc::lsp::Session& session) {
  session.receive({json({{"jsonrpc", "2.0"}, {"id", 0}, {"method", "initialize"}, {"params", json::object()}}).dump(),
                   json({{"jsonrpc", "2.0"}, {"method", "initialized"}, {"params", json::object()}}).dump()});
  return nullptr;
}

// The diagnostics a fresh server publishes for `text` (the reference for the synced one).
json freshDiagnostics(const std::string& uri, const std::string& text) {
  btgc::lsp::Session session(options());
  initialize(session);
  session.receive({json({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"},
                         {"params", {{"textDocument", {{"uri", uri}, {"languageId", "btg"}, {"version", 1}, {"text", text}}}}}})
                       .dump()});
  for (const json& m : parseAll(session.idle()))
    if (m.value("method", "") == "textDocument/publishDiagnostics") return m["params"]["diagnostics"];
  return nullptr;
}

TEST_CASE("thousands of random edits: the server answers every request and stays in sync") {
  // A fixed seed, so a failure reproduces; BTGC_FUZZ_SEED=N explores others.
  const char* seed_override = std::getenv("BTGC_FUZZ_SEED");
  const unsigned seed = seed_override ? static_cast<unsigned>(std::strtoul(seed_override, nullptr, 10)) : 20261217;
  MESSAGE("seed " << seed);
  Fuzzer fuzz(seed);
  btgc::lsp::Session session(options());
  initialize(session);

  const std::vector<std::string> files = examples();
  REQUIRE(files.size() >= 5);
  const auto start = std::chrono::steady_clock::now();
  std::size_t edits = 0, requests = 0, publications = 0, sync_checks = 0;
  int next_id = 1;
  double memory_after_first_round = 0;
  for (int round = 0; round < 5; ++round) {
    if (round == 1) memory_after_first_round = residentMiB();
    const std::string path = files[fuzz.below(files.size())];
    const std::string uri = "file://" + path;
    std::string text = readFile(path);
    std::int64_t version = 1;
    session.receive({json({{"jsonrpc", "2.0"}, {"method", "textDocument/didOpen"},
                           {"params", {{"textDocument", {{"uri", uri}, {"languageId", "btg"}, {"version", version}, {"text", text}}}}}})
                         .dump()});
    for (int step = 0; step < 600; ++step) {
      // An edit: replace a random range (often empty, i.e. an insertion) by random text.
      std::size_t begin = boundary(text, fuzz.below(text.size() + 1));
      std::size_t end = boundary(text, std::min(text.size(), begin + (fuzz.below(3) == 0 ? fuzz.below(30) : 0)));
      std::string replacement = fuzz.below(4) == 0 ? "" : fuzz.insertion();
      json change = {{"range", {{"start", position(text, begin)}, {"end", position(text, end)}}}, {"text", replacement}};
      if (fuzz.below(200) == 0) {  // now and then the whole text at once
        change = {{"text", text}};
        replacement = text;
        begin = 0;
        end = text.size();
      }
      text.replace(begin, end - begin, replacement);
      ++version;
      ++edits;
      session.receive({json({{"jsonrpc", "2.0"}, {"method", "textDocument/didChange"},
                             {"params", {{"textDocument", {{"uri", uri}, {"version", version}}}, {"contentChanges", {change}}}}})
                           .dump()});

      if (step % 4 == 0) {  // a request at a random position
        static const char* const kMethods[] = {
            "textDocument/hover", "textDocument/definition", "textDocument/references",
            "textDocument/completion", "textDocument/prepareRename", "textDocument/rename",
            "textDocument/documentSymbol", "textDocument/formatting", "textDocument/rangeFormatting",
            "textDocument/codeAction", "workspace/symbol"};
        const std::string method = kMethods[fuzz.below(sizeof kMethods / sizeof *kMethods)];
        json at = position(text, boundary(text, fuzz.below(text.size() + 1)));
        json params = {{"textDocument", {{"uri", uri}}}, {"position", at}, {"newName", "renamed"},
                       {"range", {{"start", at}, {"end", at}}}, {"query", "a"},
                       {"context", {{"includeDeclaration", true}, {"diagnostics", json::array()}}},
                       {"options", {{"tabSize", 2}, {"insertSpaces", true}}}};
        const int id = next_id++;
        std::vector<json> replies = parseAll(session.receive(
            {json({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}}).dump()}));
        ++requests;
        REQUIRE(replies.size() == 1);
        CHECK(replies[0]["id"] == id);
        if (replies[0].contains("error")) {
          CAPTURE(method);
          CAPTURE(replies[0].dump());
          CHECK(replies[0]["error"]["code"] == -32803);  // "no name to rename here" only
        }
      }
      if (step % 10 == 9) {  // the editor pauses: diagnostics of the latest version
        for (const json& m : parseAll(session.idle())) {
          if (m.value("method", "") != "textDocument/publishDiagnostics") continue;
          ++publications;
          CHECK(m["params"]["version"] == version);
          if (step % 100 == 99) {
            ++sync_checks;
            CHECK(m["params"]["diagnostics"] == freshDiagnostics(uri, text));
          }
        }
      }
    }
    session.receive({json({{"jsonrpc", "2.0"}, {"method", "textDocument/didClose"},
                           {"params", {{"textDocument", {{"uri", uri}}}}}})
                         .dump()});
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double memory_at_end = residentMiB();
  MESSAGE("resident memory " << memory_after_first_round << " MiB after the first round, "
                             << memory_at_end << " MiB at the end");
  CHECK(memory_at_end < memory_after_first_round + 32);
  MESSAGE(edits << " edits, " << requests << " requests, " << publications << " publications, "
                << sync_checks << " sync checks in " << seconds << " s");
  CHECK(edits == 3000);
  CHECK(sync_checks >= 25);
}

}  // namespace
