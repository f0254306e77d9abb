#include "tests/runner/diagnostic_invariants.h"

#include <doctest/doctest.h>

using namespace btgc::testing;

namespace {

std::optional<std::string> twoLines(const std::string& path) {
  if (path == "a.btg") return std::string("abc\nde\n");
  return std::nullopt;
}

std::string diagnostic(const std::string& file, int line, int col, int end_line, int end_col) {
  auto at = [](int l, int c) {
    return "{\"line\": " + std::to_string(l) + ", \"col\": " + std::to_string(c) + "}";
  };
  return "[{\"code\": \"E013\", \"severity\": \"error\", \"file\": \"" + file +
         "\", \"range\": {\"start\": " + at(line, col) + ", \"end\": " + at(end_line, end_col) +
         "}, \"notes\": [], \"fixes\": []}]";
}

}  // namespace

TEST_CASE("diagnostics inside the file, with a matching exit code, pass") {
  CHECK(diagnosticInvariantViolations(0, "[]", twoLines).empty());
  CHECK(diagnosticInvariantViolations(1, diagnostic("a.btg", 1, 1, 1, 4), twoLines).empty());
  CHECK(diagnosticInvariantViolations(1, diagnostic("a.btg", 3, 1, 3, 1), twoLines).empty());
}

TEST_CASE("each broken invariant is reported") {
  CHECK(diagnosticInvariantViolations(5, "[]", twoLines).size() == 1);
  CHECK(diagnosticInvariantViolations(1, "[]", twoLines).size() == 1);  // 1 without an error
  CHECK(diagnosticInvariantViolations(0, "not json", twoLines).size() == 1);
  CHECK(diagnosticInvariantViolations(1, diagnostic("a.btg", 1, 5, 1, 5), twoLines).size() == 2);
  CHECK(diagnosticInvariantViolations(1, diagnostic("a.btg", 4, 1, 4, 1), twoLines).size() == 2);
  CHECK(diagnosticInvariantViolations(1, diagnostic("a.btg", 2, 2, 1, 1), twoLines).size() == 1);
  // A file that cannot be read counts as empty: 1:1 is its only position.
  CHECK(diagnosticInvariantViolations(1, diagnostic("b.btg", 1, 1, 1, 1), twoLines).empty());
  CHECK(diagnosticInvariantViolations(1, diagnostic("b.btg", 1, 2, 1, 2), twoLines).size() == 2);
  std::string no_range =
      "[{\"code\": \"E013\", \"severity\": \"error\", \"file\": \"a.btg\", \"range\": null, "
      "\"notes\": [], \"fixes\": []}]";
  CHECK(diagnosticInvariantViolations(1, no_range, twoLines).size() == 1);
  std::string unknown_code =
      "[{\"code\": \"E999\", \"severity\": \"error\", \"file\": \"a.btg\", \"range\": null, "
      "\"notes\": [], \"fixes\": []}]";
  CHECK(diagnosticInvariantViolations(1, unknown_code, twoLines).size() == 2);
}
