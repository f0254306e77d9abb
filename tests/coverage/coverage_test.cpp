// The diagnostic table is the contract: every kind must be exercised by a golden test and
// documented in docs/diagnostics.md. These tests read the test files and the doc, so a new row in
// diagnostic_kinds.def fails here until it has a test and an entry.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "compiler/diagnostics/diagnostics.h"
#include "tests/runner/golden_file.h"

namespace fs = std::filesystem;
using namespace btgc;
using namespace btgc::golden;

namespace {

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct GoldenTestSummary {
  std::string name;               // relative to tests/golden
  bool expects_failure;           // fail_ prefix
  std::set<std::string> reported;  // codes in the expected output as `error[E031]`/`warning[W001]`
  std::set<std::string> allowed;   // codes silenced by `// btg-allow(...)` or `--allow`
};

// A code or a short name ("W005", "unused-predicate") -> the code, if it is one.
std::optional<std::string> codeOf(const std::string& word) {
  auto kind = kindFromCode(word);
  if (!kind) return std::nullopt;
  return std::string(info(*kind).code);
}

std::vector<GoldenTestSummary> goldenTests() {
  const fs::path root = fs::path(BTGC_SOURCE_ROOT) / "tests" / "golden";
  std::vector<GoldenTestSummary> tests;
  if (!fs::is_directory(root)) return tests;
  static const std::regex reported(R"((error|warning)\[([EW][0-9]+)\])");
  static const std::regex allow_comment(R"(btg-allow\(([^)]*)\))");
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->is_directory() && it->path().filename() == "fixtures") {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || it->path().extension() != ".btg") continue;
    GoldenFile file = GoldenFile::parse(readFile(it->path()));
    GoldenTestSummary test{fs::relative(it->path(), root).string(),
                           it->path().filename().string().rfind("fail_", 0) == 0, {}, {}};
    for (Stream stream : {Stream::Stdout, Stream::Stderr})
      for (const std::string& line : file.expected(stream))
        for (auto m = std::sregex_iterator(line.begin(), line.end(), reported);
             m != std::sregex_iterator(); ++m)
          test.reported.insert((*m)[2].str());
    for (const std::string& line : file.lines) {
      if (GoldenFile::checkLineStream(line)) continue;
      for (auto m = std::sregex_iterator(line.begin(), line.end(), allow_comment);
           m != std::sregex_iterator(); ++m) {
        std::istringstream words(std::regex_replace((*m)[1].str(), std::regex(","), " "));
        for (std::string word; words >> word;)
          if (auto code = codeOf(word)) test.allowed.insert(*code);
      }
    }
    for (std::size_t i = 0; i + 1 < file.args.size(); ++i)
      if (file.args[i] == "--allow")
        if (auto code = codeOf(file.args[i + 1])) test.allowed.insert(*code);
    for (const std::string& arg : file.args)
      if (arg.rfind("--allow=", 0) == 0)
        if (auto code = codeOf(arg.substr(8))) test.allowed.insert(*code);
    tests.push_back(std::move(test));
  }
  return tests;
}

std::string join(const std::vector<std::string>& codes) {
  std::string out;
  for (const auto& c : codes) out += (out.empty() ? "" : " ") + c;
  return out;
}

}  // namespace

TEST_CASE("every diagnostic kind appears in the expected output of a golden test") {
  auto tests = goldenTests();
  std::vector<std::string> missing;
  for (const auto& kind : allDiagnosticKinds())
    if (std::none_of(tests.begin(), tests.end(),
                     [&](const auto& t) { return t.reported.count(kind.code); }))
      missing.push_back(kind.code);
  INFO("kinds without a golden test (expected `error[CODE]` in some CHECK line): " << join(missing));
  CHECK(missing.empty());
}

TEST_CASE("every error kind has a fail_ test that reports it") {
  auto tests = goldenTests();
  std::vector<std::string> missing;
  for (const auto& kind : allDiagnosticKinds())
    if (kind.severity == Severity::Error &&
        std::none_of(tests.begin(), tests.end(), [&](const auto& t) {
          return t.expects_failure && t.reported.count(kind.code);
        }))
      missing.push_back(kind.code);
  INFO("errors without a fail_ test: " << join(missing));
  CHECK(missing.empty());
}

TEST_CASE("every warning kind has a passing test where it is suppressed") {
  auto tests = goldenTests();
  std::vector<std::string> missing;
  for (const auto& kind : allDiagnosticKinds())
    if (kind.severity == Severity::Warning &&
        std::none_of(tests.begin(), tests.end(), [&](const auto& t) {
          return !t.expects_failure && t.allowed.count(kind.code) && !t.reported.count(kind.code);
        }))
      missing.push_back(kind.code);
  INFO("warnings without a test that silences them (btg-allow or --allow): " << join(missing));
  CHECK(missing.empty());
}

TEST_CASE("docs/diagnostics.md documents exactly the codes of the table, in its order") {
  std::string doc = readFile(fs::path(BTGC_SOURCE_ROOT) / "docs" / "diagnostics.md");
  REQUIRE_FALSE(doc.empty());
  std::set<std::string> table;
  for (const auto& kind : allDiagnosticKinds()) table.insert(kind.code);

  std::vector<std::string> undocumented, unknown;
  for (const auto& kind : allDiagnosticKinds())
    if (!std::regex_search(doc, std::regex(std::string("\\b") + kind.code + "\\b")))
      undocumented.push_back(kind.code);
  static const std::regex code(R"(\b[EW][0-9]{3}\b)");
  std::set<std::string> seen;
  for (auto m = std::sregex_iterator(doc.begin(), doc.end(), code); m != std::sregex_iterator(); ++m)
    if (!table.count(m->str()) && seen.insert(m->str()).second) unknown.push_back(m->str());
  INFO("in the table but not in docs/diagnostics.md: " << join(undocumented));
  CHECK(undocumented.empty());
  INFO("in docs/diagnostics.md but not in the table: " << join(unknown));
  CHECK(unknown.empty());

  // Each code has a section "### E031 ..." and the sections follow the table's order.
  static const std::regex heading(R"(^###\s+([EW][0-9]{3})\b)", std::regex::multiline);
  std::vector<std::string> sections;
  for (auto m = std::sregex_iterator(doc.begin(), doc.end(), heading); m != std::sregex_iterator(); ++m)
    sections.push_back((*m)[1].str());
  std::vector<std::string> expected;
  for (const auto& kind : allDiagnosticKinds()) expected.push_back(kind.code);
  CHECK(join(sections) == join(expected));
}
