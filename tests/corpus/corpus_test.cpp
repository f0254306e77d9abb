// Hostile inputs: whatever the input, btgc ends with exit code 0 or 1, never crashes or reports
// an internal error, and every diagnostic points at a line and column that exist in its file.
// Committed inputs are in tests/corpus/inputs/; big ones are generated here (not committed).
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "compiler/driver/driver.h"
#include "tests/runner/diagnostic_invariants.h"

namespace fs = std::filesystem;
using namespace btgc;

namespace {

struct Corpus {
  RealFileSystem real;
  OverlayFileSystem files{&real};
  driver::DriverEnvironment environment;
  Corpus() { environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib"; }

  // Runs `command --diagnostics-format=json path` and returns the broken invariants.
  std::vector<std::string> violations(const std::string& command, const std::string& path) {
    std::ostringstream out, err;
    int code;
    try {
      code = driver::Run({command, "--diagnostics-format=json", path}, files, out, err,
                         environment);
    } catch (const std::exception& e) {
      return {std::string("uncaught exception: ") + e.what()};
    }
    auto read = [this](const std::string& file) -> std::optional<std::string> {
      FileSystem::Status status;
      std::string reason;
      return files.read(file, status, reason);
    };
    std::vector<std::string> problems = testing::diagnosticInvariantViolations(code, out.str(), read);
    if (!err.str().empty()) problems.push_back("unexpected stderr: " + err.str().substr(0, 500));
    return problems;
  }

  void checkBoth(const std::string& path) {
    for (const char* command : {"check", "lint"}) {
      CAPTURE(path);
      CAPTURE(command);
      auto problems = violations(command, path);
      std::string all;
      for (const auto& p : problems) all += p.substr(0, 300) + "\n";
      CHECK_MESSAGE(problems.empty(), all);
    }
  }
};

std::vector<std::string> committedInputs() {
  std::vector<std::string> inputs;
  for (const auto& entry : fs::directory_iterator(fs::path(BTGC_SOURCE_ROOT) / "tests/corpus/inputs"))
    inputs.push_back(entry.path().string());
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

constexpr std::size_t kTenMegabytes = 10u << 20;
const std::string kHeader = "domain d;\nimport \"std/manipulation.btg\";\n";

}  // namespace

TEST_CASE("committed hostile inputs") {
  Corpus corpus;
  auto inputs = committedInputs();
  REQUIRE(inputs.size() >= 20);
  for (const auto& input : inputs) corpus.checkBoth(input);
}

TEST_CASE("a path that does not exist, and the corpus folder itself") {
  Corpus corpus;
  corpus.checkBoth("/nonexistent/dir/x.btg");
  corpus.checkBoth(std::string(BTGC_SOURCE_ROOT) + "/tests/corpus/inputs");
}

// Each generated input is its own test case, so each gets its own ctest timeout.
TEST_CASE("generated: a 10 MB identifier") {
  Corpus corpus;
  corpus.files.set("/gen/long_identifier.btg",
                   kHeader + "type " + std::string(kTenMegabytes, 'a') + " : nosuch;\n");
  corpus.checkBoth("/gen/long_identifier.btg");
}

TEST_CASE("generated: a 10 MB comment without a final newline") {
  Corpus corpus;
  corpus.files.set("/gen/long_comment.btg", kHeader + "// " + std::string(kTenMegabytes, 'c'));
  corpus.checkBoth("/gen/long_comment.btg");
}

TEST_CASE("generated: a 10 MB line of unclosed literals") {
  Corpus corpus;
  corpus.files.set("/gen/long_garbage_line.btg",
                   kHeader + repeat("On(a, ", kTenMegabytes / 6) + "\n");
  corpus.checkBoth("/gen/long_garbage_line.btg");
}

TEST_CASE("generated: a 3 MB line of valid declarations") {
  Corpus corpus;
  std::string line;
  for (int i = 0; i < 150000; ++i) line += "predicate P" + std::to_string(i) + "(x: t); ";
  corpus.files.set("/gen/long_valid_line.btg", kHeader + "type t;\n" + line + "\n");
  corpus.checkBoth("/gen/long_valid_line.btg");
}

constexpr std::size_t kDepth = 100000;

TEST_CASE("generated: 100k nested parentheses") {
  Corpus corpus;
  corpus.files.set("/gen/deep_parens.btg",
                   kHeader + "policy p(r: arm, x: movable) {\n  reach(r, " + std::string(kDepth, '(') +
                       "x.grasp" + std::string(kDepth, ')') + ", 0deg);\n}\n");
  corpus.checkBoth("/gen/deep_parens.btg");
}

TEST_CASE("generated: 100k nested calls") {
  Corpus corpus;
  corpus.files.set("/gen/deep_calls.btg",
                   kHeader + "policy p(r: arm, x: movable) {\n  reach(r, " + repeat("above(", kDepth) +
                       "x.grasp" + repeat(", 1cm)", kDepth) + ", 0deg);\n}\n");
  corpus.checkBoth("/gen/deep_calls.btg");
}

TEST_CASE("generated: 100k nested braces, and 100k unclosed parentheses") {
  Corpus corpus;
  corpus.files.set("/gen/deep_braces.btg", kHeader + std::string(kDepth, '{') + std::string(kDepth, '}'));
  corpus.checkBoth("/gen/deep_braces.btg");
  corpus.files.set("/gen/unclosed_parens.btg", kHeader + "predicate P" + std::string(kDepth, '('));
  corpus.checkBoth("/gen/unclosed_parens.btg");
}

TEST_CASE("generated: 100k repeated `not`") {
  Corpus corpus;
  corpus.files.set("/gen/many_nots.btg",
                   kHeader + "action A(r: arm) {\n  pre: " + repeat("not ", kDepth) + "HandEmpty(r);\n}\n");
  corpus.checkBoth("/gen/many_nots.btg");
}

TEST_CASE("generated: thousands of errors") {
  Corpus corpus;
  // 5,000 unknown types: each error looks for a "did you mean" among all declared names.
  std::string many_errors = kHeader;
  for (int i = 0; i < 5000; ++i) many_errors += "type t" + std::to_string(i) + " : nosuch;\n";
  corpus.files.set("/gen/many_errors.btg", many_errors);
  corpus.checkBoth("/gen/many_errors.btg");
}

TEST_CASE("generated: 200k stray control bytes") {
  Corpus corpus;
  corpus.files.set("/gen/many_stray_bytes.btg", kHeader + std::string(200000, '\x01'));
  corpus.checkBoth("/gen/many_stray_bytes.btg");
}
