// Golden tests in the Carbon style: a .btg file carries its own expectations as comments.
//
//   // ARGS: lint %s                     (optional; default `check %s`; %s = the file's name)
//   // AUTOUPDATE                        (exactly one: the file may be rewritten by update.sh)
//   // CHECK:STDERR: fail_x.btg:[[@LINE+1]]:11: error[E031]: unknown type 'blok'
//   object a: blok;
//   // CHECK:STDOUT: ...
//
// Expected stderr lines of a diagnostic sit just above the line it points at and refer to lines
// relatively ([[@LINE+1]]), so inserting a line above a test does not change its expectations.
// This file holds the pure logic (parse, compare, regenerate); golden_main.cpp runs the driver.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace btgc::golden {

enum class Stream { Stdout, Stderr };

struct GoldenFile {
  std::vector<std::string> lines;     // the file split at '\n' (a final '\n' adds no line)
  bool trailing_newline = true;
  std::vector<std::string> args;      // `// ARGS:` split at spaces, default {"check", "%s"}
  int autoupdate_markers = 0;

  static GoldenFile parse(const std::string& text);
  std::string text() const;
  // Is line `index` (0-based) an expectation rather than part of the input?
  static std::optional<Stream> checkLineStream(const std::string& line);
  // The expected lines of a stream, in file order, with [[@LINE+N]] made absolute.
  std::vector<std::string> expected(Stream stream) const;
};

// Splits output into lines (a final '\n' adds no line).
std::vector<std::string> splitLines(const std::string& text);

// Output as tests see it: `replacements` (prefix -> substitute, applied in order) make paths
// independent of where the checkout lives.
std::string normalizeOutput(std::string text,
                            const std::vector<std::pair<std::string, std::string>>& replacements);

// The file with every expectation regenerated from actual (normalised) output: stderr blocks of
// a diagnostic above the line it points at (never out of output order), lines referring to the
// file itself by [[@LINE+N]], stdout at the end. `file_name` is how the output names the file.
std::string regenerate(const GoldenFile& file, const std::vector<std::string>& stdout_lines,
                       const std::vector<std::string>& stderr_lines, const std::string& file_name);

// A readable line diff ("-expected", "+actual"); empty when equal.
std::string diffLines(const std::vector<std::string>& expected,
                      const std::vector<std::string>& actual);

}  // namespace btgc::golden
