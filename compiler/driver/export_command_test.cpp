#include "compiler/driver/export_command.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "compiler/driver/driver.h"

using namespace btgc;
using namespace btgc::driver;

namespace {

int runExport(std::vector<std::string> args, std::string& err) {
  RealFileSystem fs;
  DriverEnvironment environment;
  environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib";
  std::ostringstream out, errors;
  int code = Run(args, fs, out, errors, environment);
  err = errors.str();
  return code;
}

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("btgc_export_" + std::to_string(getpid()) + name);
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace

TEST_CASE("btgc export writes PDDL and trees into a new directory") {
  std::filesystem::path dir = freshDir("a") / "nested";
  std::string err;
  int code = runExport({"export", std::string(BTGC_SOURCE_ROOT) + "/examples/cover.btg", "--pddl",
                        "--xml", "--dot", "--json", "-o", dir.string()},
                       err);
  CHECK(code == 0);
  CHECK(err.empty());
  for (const char* file : {"domain.pddl", "Cover-easy.pddl", "Cover-medium.pddl", "Cover-hard.pddl",
                           "Cover.xml", "Cover.dot", "Cover.json"})
    CHECK(std::filesystem::is_regular_file(dir / file));
  std::filesystem::remove_all(dir.parent_path());
}

TEST_CASE("btgc export needs to be told what to export") {
  std::string err;
  int code = runExport({"export", std::string(BTGC_SOURCE_ROOT) + "/examples/cover.btg", "-o",
                        freshDir("b").string()},
                       err);
  CHECK(code == static_cast<int>(ExitCode::Usage));
  CHECK(err.find("say what to export") != std::string::npos);
}
