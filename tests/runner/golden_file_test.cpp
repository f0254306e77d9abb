#include "tests/runner/golden_file.h"

#include <doctest/doctest.h>

using namespace btgc::golden;

namespace {
using Lines = std::vector<std::string>;
}

TEST_CASE("a golden file: ARGS, the AUTOUPDATE marker and its expectations") {
  GoldenFile f = GoldenFile::parse(
      "// ARGS: lint --allow W005 %s\n"
      "// AUTOUPDATE\n"
      "// CHECK:STDERR: x.btg:[[@LINE+1]]:3: error[E013]: bad\n"
      "a bad line\n"
      "  // CHECK:STDERR: x.btg:[[@LINE-2]]:1: note: [[@LINE]]\n"
      "// CHECK:STDOUT: out\n"
      "// CHECK:STDOUT:\n");
  CHECK(f.args == Lines{"lint", "--allow", "W005", "%s"});
  CHECK(f.autoupdate_markers == 1);
  CHECK(f.expected(Stream::Stderr) == Lines{"x.btg:4:3: error[E013]: bad", "x.btg:3:1: note: 5"});
  CHECK(f.expected(Stream::Stdout) == Lines{"out", ""});
  CHECK(GoldenFile::parse("domain d;\n").args == Lines{"check", "%s"});
  CHECK(GoldenFile::parse("domain d;").text() == "domain d;");
}

TEST_CASE("regenerate: a diagnostic's lines go above the line it points at, relatively") {
  GoldenFile f = GoldenFile::parse("// AUTOUPDATE\ndomain d;\ntype t : nosuch;\n");
  std::string updated = regenerate(
      f, {"dumped"},
      {"fail_x.btg:3:10: error[E031]: unknown type 'nosuch'", "type t : nosuch;", "         ^~~~~~"},
      "fail_x.btg");
  CHECK(updated ==
        "// AUTOUPDATE\n"
        "domain d;\n"
        "// CHECK:STDERR: fail_x.btg:[[@LINE+3]]:10: error[E031]: unknown type 'nosuch'\n"
        "// CHECK:STDERR: type t : nosuch;\n"
        "// CHECK:STDERR:          ^~~~~~\n"
        "type t : nosuch;\n"
        "// CHECK:STDOUT: dumped\n");
  // The expectations read back are what the compiler will print for the regenerated file.
  GoldenFile again = GoldenFile::parse(updated);
  CHECK(again.expected(Stream::Stderr)[0] == "fail_x.btg:6:10: error[E031]: unknown type 'nosuch'");
  // Regenerating from that output again changes nothing (update is a fixed point).
  CHECK(regenerate(again, {"dumped"},
                   {"fail_x.btg:6:10: error[E031]: unknown type 'nosuch'", "type t : nosuch;",
                    "         ^~~~~~"},
                   "fail_x.btg") == updated);
}

TEST_CASE("regenerate: old expectations are dropped; output order is kept") {
  GoldenFile f = GoldenFile::parse(
      "// AUTOUPDATE\n"
      "type a;\n"
      "// CHECK:STDERR: stale\n"
      "type b;\n"
      "type a;\n");
  // The second diagnostic's note points back at line 2; the note stays in its block.
  std::string updated = regenerate(
      f, {},
      {"t.btg:5:6: error[E030]: type 'a' is already declared", "t.btg:2:6: note: first here",
       "other.btg:9:1: error[E013]: in another file"},
      "t.btg");
  CHECK(updated ==
        "// AUTOUPDATE\n"
        "type a;\n"
        "type b;\n"
        "// CHECK:STDERR: t.btg:[[@LINE+3]]:6: error[E030]: type 'a' is already declared\n"
        "// CHECK:STDERR: t.btg:[[@LINE-3]]:6: note: first here\n"
        "// CHECK:STDERR: other.btg:9:1: error[E013]: in another file\n"
        "type a;\n");
}

TEST_CASE("regenerate: the end-of-file position stays the end of the file") {
  GoldenFile f = GoldenFile::parse("// AUTOUPDATE\naction A {\n");
  std::string updated =
      regenerate(f, {"x"}, {"t.btg:3:1: error[E013]: expected '}' at the end of the file"}, "t.btg");
  CHECK(updated ==
        "// AUTOUPDATE\n"
        "action A {\n"
        "// CHECK:STDERR: t.btg:[[@LINE+2]]:1: error[E013]: expected '}' at the end of the file\n"
        "// CHECK:STDOUT: x\n");
  // Four lines and a final newline: the end of the file is line 5.
  CHECK(GoldenFile::parse(updated).expected(Stream::Stderr)[0].rfind("t.btg:5:1:", 0) == 0);
}

TEST_CASE("regenerate: output without a location goes below the header; other files' lines stay") {
  GoldenFile f = GoldenFile::parse("// ARGS: check %s\n// AUTOUPDATE\ntype a;\n");
  std::string updated = regenerate(f, {}, {"btgc check: error: bad", "fixtures/t.btg:1:1: x"}, "t.btg");
  CHECK(updated ==
        "// ARGS: check %s\n"
        "// AUTOUPDATE\n"
        "// CHECK:STDERR: btgc check: error: bad\n"
        "// CHECK:STDERR: fixtures/t.btg:1:1: x\n"
        "type a;\n");
}

TEST_CASE("normalised output and diffs") {
  CHECK(normalizeOutput("/r/t/x.btg and /r/stdlib/s.btg", {{"/r/t/", ""}, {"/r/", ""}}) ==
        "x.btg and stdlib/s.btg");
  CHECK(diffLines({"a", "b"}, {"a", "b"}).empty());
  CHECK(diffLines({"a", "b", "c"}, {"a", "x", "c"}) == "  a\n- b\n+ x\n  c\n");
  CHECK(splitLines("a\n\nb\n") == Lines{"a", "", "b"});
}
