// The golden-test runner: runs the driver in-process on each test file and compares its output
// with the file's expectations, or (--update) rewrites them.
//
//   btgc_golden_test [--update] PATH...     PATH: a .btg test or a folder of them
//
// Each test runs in its own folder with its own name as the path (`check fail_x.btg`), so the
// output names it the way the expectations do; absolute paths of the test folder and the source
// tree are removed as well. Folders named `fixtures` hold files tests import, not tests.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "compiler/driver/driver.h"
#include "tests/runner/golden_file.h"

namespace fs = std::filesystem;
using namespace btgc;
using namespace btgc::golden;

namespace {

struct Output {
  int exit_code;
  std::vector<std::string> out, err;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Output runTest(const GoldenFile& test, const fs::path& path) {
  const fs::path dir = path.parent_path();
  if (::chdir(dir.c_str()) != 0) return {-1, {}, {"cannot enter " + dir.string()}};
  // %o: a fresh scratch folder outside the source tree for commands that write files (it shows
  // as OUT in the output), so a test never leaves .btg files where the test glob finds them.
  const fs::path scratch = fs::temp_directory_path() /
                           ("btgc-golden-" + std::to_string(::getpid()) + "-" + path.stem().string());
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  std::vector<std::string> args;
  for (const std::string& arg : test.args) {
    std::string expanded = arg;
    for (auto at = expanded.find("%s"); at != std::string::npos; at = expanded.find("%s"))
      expanded.replace(at, 2, path.filename().string());
    for (auto at = expanded.find("%o"); at != std::string::npos; at = expanded.find("%o"))
      expanded.replace(at, 2, scratch.string());
    args.push_back(expanded);
  }
  driver::DriverEnvironment environment;  // nothing from the machine: no $BTGC_STDLIB, no tty
  environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib";
  environment.current_dir = dir.string();

  RealFileSystem files;
  std::ostringstream out, err;
  int code;
  try {
    code = driver::Run(args, files, out, err, environment);
  } catch (const std::exception& e) {
    err << "internal error: uncaught exception: " << e.what() << "\n";
    code = static_cast<int>(driver::ExitCode::InternalError);
  }
  fs::remove_all(scratch, ignored);
  const std::vector<std::pair<std::string, std::string>> paths{
      {scratch.string(), "OUT"}, {dir.string() + "/", ""}, {std::string(BTGC_SOURCE_ROOT) + "/", ""}};
  return {code, splitLines(normalizeOutput(out.str(), paths)),
          splitLines(normalizeOutput(err.str(), paths))};
}

// Problems with a test's result, empty when it passes.
std::string problems(const GoldenFile& test, const fs::path& path, const Output& output) {
  std::string report;
  if (test.autoupdate_markers != 1)
    report += "needs exactly one `// AUTOUPDATE` line, found " +
              std::to_string(test.autoupdate_markers) + "\n";
  bool expect_failure = path.filename().string().rfind("fail_", 0) == 0;
  if (output.exit_code == static_cast<int>(driver::ExitCode::InternalError))
    report += "internal error (exit 5)\n";
  else if (expect_failure != (output.exit_code != 0))
    report += "exit code " + std::to_string(output.exit_code) + ", but the file name " +
              (expect_failure ? "starts" : "does not start") +
              " with `fail_` (a test is named fail_ exactly when the run fails)\n";
  // `path: error[E...]` without a line and column: a diagnostic without a valid span (a bug).
  static const std::regex unlocated(R"(^[^ :]+: (error|warning)\[[EW][0-9]+\]: )");
  for (const std::string& line : output.err)
    if (std::regex_search(line, unlocated))
      report += "a diagnostic without a location (an internal bug): " + line + "\n";
  if (std::string diff = diffLines(test.expected(Stream::Stdout), output.out); !diff.empty())
    report += "stdout differs (- expected, + actual):\n" + diff;
  if (std::string diff = diffLines(test.expected(Stream::Stderr), output.err); !diff.empty())
    report += "stderr differs (- expected, + actual):\n" + diff;
  return report;
}

// Rewrites the expectations until the file agrees with its own output. Inserting stderr lines
// moves absolute line numbers printed on stdout (JSON), so a second round may be needed.
bool update(const fs::path& path) {
  for (int round = 0; round < 3; ++round) {
    std::string text = readFile(path);
    GoldenFile test = GoldenFile::parse(text);
    if (test.autoupdate_markers != 1) {
      std::cerr << path.string() << ": not updated: needs exactly one `// AUTOUPDATE` line\n";
      return false;
    }
    Output output = runTest(test, path);
    std::string updated = regenerate(test, output.out, output.err, path.filename().string());
    if (updated == text) {
      std::string report = problems(test, path, output);
      if (!report.empty()) std::cerr << path.string() << ":\n" << report;
      return report.empty();
    }
    std::ofstream(path, std::ios::binary) << updated;
  }
  std::cerr << path.string() << ": the expectations did not settle after 3 rounds\n";
  return false;
}

bool check(const fs::path& path) {
  GoldenFile test = GoldenFile::parse(readFile(path));
  std::string report = problems(test, path, runTest(test, path));
  if (!report.empty())
    std::cerr << path.string() << ": FAILED\n" << report
              << "(run tests/golden/update.sh to accept the new output, then review git diff)\n";
  return report.empty();
}

std::vector<fs::path> testsIn(const fs::path& root) {
  std::vector<fs::path> tests;
  if (!fs::is_directory(root)) return {root};
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->is_directory() && it->path().filename() == "fixtures") it.disable_recursion_pending();
    else if (it->is_regular_file() && it->path().extension() == ".btg") tests.push_back(it->path());
  }
  std::sort(tests.begin(), tests.end());
  return tests;
}

}  // namespace

int main(int argc, char** argv) {
  bool updating = false;
  std::vector<fs::path> tests;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--update") {
      updating = true;
      continue;
    }
    for (const fs::path& test : testsIn(fs::absolute(arg).lexically_normal())) tests.push_back(test);
  }
  if (tests.empty()) {
    std::cerr << "usage: btgc_golden_test [--update] PATH...   (no tests found)\n";
    return 2;
  }
  int failures = 0;
  for (const fs::path& test : tests) failures += !(updating ? update(test) : check(test));
  if (tests.size() > 1)
    std::cerr << tests.size() - failures << " of " << tests.size() << " golden tests "
              << (updating ? "updated and passing" : "passed") << "\n";
  return failures == 0 ? 0 : 1;
}
