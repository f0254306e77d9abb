// What must hold for any input, however hostile: the corpus test and the fuzz target assert it.
//   - the run ends with exit code 0 or 1 (never a usage error, never an internal error);
//   - the output is a JSON array of diagnostics, each with a code from the table;
//   - every diagnostic, note and fix has a range inside its file: lines and columns that exist.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace btgc::testing {

// Reads the file a diagnostic names (as printed), or nullopt if it cannot.
using ReadFile = std::function<std::optional<std::string>(const std::string& path)>;

// `json` is the stdout of `btgc check|lint --diagnostics-format=json ...`. Returns one line per
// violation; empty when every invariant holds.
std::vector<std::string> diagnosticInvariantViolations(int exit_code, const std::string& json,
                                                       const ReadFile& read_file);

}  // namespace btgc::testing
