#include "tests/runner/diagnostic_invariants.h"

#include <map>

#include <nlohmann/json.hpp>

#include "compiler/diagnostics/diagnostics.h"

namespace btgc::testing {
namespace {

// Line lengths of a file, split the way SourceFile splits it (a final '\n' opens an empty line).
std::vector<std::size_t> lineLengths(const std::string& text) {
  std::vector<std::size_t> lengths;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n') {
      std::size_t length = i - start;
      if (length > 0 && text[i - 1] == '\r') --length;
      lengths.push_back(length);
      start = i + 1;
    }
  }
  return lengths;
}

class Checker {
 public:
  explicit Checker(const ReadFile& read_file) : read_file_(read_file) {}

  void location(const nlohmann::json& item, const std::string& what) {
    if (!item.contains("file") || !item["file"].is_string())
      return fail(what + ": no file");
    const std::string file = item["file"];
    if (!item.contains("range") || item["range"].is_null())
      return fail(what + " in " + file + ": no range (a diagnostic without a valid span)");
    // A file that cannot be read (missing, a directory) is an empty file: only 1:1 is inside it.
    const std::vector<std::size_t>* lines = linesOf(file);
    const auto& range = item["range"];
    auto position = [&](const char* end) -> std::pair<std::size_t, std::size_t> {
      const auto& p = range.at(end);
      return {p.at("line").get<std::size_t>(), p.at("col").get<std::size_t>()};
    };
    auto [start_line, start_col] = position("start");
    auto [end_line, end_col] = position("end");
    for (auto [line, col] : {std::pair{start_line, start_col}, std::pair{end_line, end_col}}) {
      if (line < 1 || line > lines->size()) {
        fail(what + " in " + file + ": line " + std::to_string(line) + " of " +
             std::to_string(lines->size()));
      } else if (col < 1 || col > (*lines)[line - 1] + 1) {
        fail(what + " in " + file + ": column " + std::to_string(col) + " on line " +
             std::to_string(line) + " of length " + std::to_string((*lines)[line - 1]));
      }
    }
    if (std::pair{end_line, end_col} < std::pair{start_line, start_col})
      fail(what + " in " + file + ": the range ends before it starts");
  }

  void fail(std::string message) { violations.push_back(std::move(message)); }
  std::vector<std::string> violations;

 private:
  const std::vector<std::size_t>* linesOf(const std::string& file) {
    auto it = cache_.find(file);
    if (it == cache_.end()) {
      std::optional<std::string> text = read_file_(file);
      it = cache_.emplace(file, lineLengths(text ? *text : std::string())).first;
    }
    return &it->second;
  }
  const ReadFile& read_file_;
  std::map<std::string, std::vector<std::size_t>> cache_;
};

}  // namespace

std::vector<std::string> diagnosticInvariantViolations(int exit_code, const std::string& json,
                                                       const ReadFile& read_file) {
  Checker checker(read_file);
  if (exit_code != 0 && exit_code != 1)
    checker.fail("exit code " + std::to_string(exit_code) + " (expected 0 or 1)");
  nlohmann::json diagnostics = nlohmann::json::parse(json, nullptr, /*allow_exceptions=*/false);
  if (!diagnostics.is_array()) {
    checker.fail("stdout is not a JSON array of diagnostics");
    return checker.violations;
  }
  bool any_error = false;
  for (std::size_t i = 0; i < diagnostics.size(); ++i) {
    const auto& d = diagnostics[i];
    std::string what = "diagnostic " + std::to_string(i);
    try {
      std::string code = d.at("code");
      what += " (" + code + ")";
      if (!kindFromCode(code)) checker.fail(what + ": not a code of the table");
      any_error |= d.at("severity") == "error";
      checker.location(d, what);
      for (const auto& note : d.at("notes")) checker.location(note, what + " note");
      for (const auto& fix : d.at("fixes")) checker.location(fix, what + " fix");
    } catch (const nlohmann::json::exception& e) {
      checker.fail(what + ": malformed: " + e.what());
    }
  }
  if (any_error != (exit_code == 1))
    checker.fail(any_error ? "errors were reported but the exit code is " + std::to_string(exit_code)
                           : "exit code 1 without an error diagnostic");
  return checker.violations;
}

}  // namespace btgc::testing
