// Every shipped .btg file must check cleanly: examples/ and the stdlib. The folders are listed
// when the test runs, so a new example is covered without touching this file.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "compiler/driver/driver.h"

namespace fs = std::filesystem;
using namespace btgc;

namespace {

std::vector<std::string> btgFilesUnder(const fs::path& root) {
  std::vector<std::string> files;
  if (!fs::is_directory(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".btg")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

void checkAll(const fs::path& root) {
  RealFileSystem files;
  driver::DriverEnvironment environment;
  environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib";
  auto inputs = btgFilesUnder(root);
  REQUIRE_FALSE(inputs.empty());
  for (const auto& input : inputs) {
    std::ostringstream out, err;
    int code = driver::Run({"check", input}, files, out, err, environment);
    CAPTURE(input);
    CHECK_MESSAGE(code == 0, err.str());
    CHECK(err.str().empty());
  }
}

}  // namespace

TEST_CASE("every example checks without errors or warnings") {
  checkAll(fs::path(BTGC_SOURCE_ROOT) / "examples");
}

TEST_CASE("every stdlib file checks without errors or warnings") {
  checkAll(fs::path(BTGC_SOURCE_ROOT) / "stdlib" / "std");
}
