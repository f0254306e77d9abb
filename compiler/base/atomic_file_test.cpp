#include "compiler/base/atomic_file.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace btgc;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::filesystem::path freshDir(const char* name) {
  auto dir = std::filesystem::temp_directory_path() / ("btgc_atomic_" + std::to_string(getpid()) + name);
  std::filesystem::remove_all(dir);
  return dir;
}
}  // namespace

TEST_CASE("an atomic write replaces the file and leaves nothing behind") {
  std::filesystem::path dir = freshDir("a");
  std::string error;
  REQUIRE(createDirectories((dir / "x" / "y").string(), error));
  std::string file = (dir / "x" / "y" / "out.xml").string();
  REQUIRE(writeFileAtomically(file, "first", error));
  CHECK(slurp(file) == "first");
  REQUIRE(writeFileAtomically(file, "second, longer", error));
  CHECK(slurp(file) == "second, longer");
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "x" / "y")) {
    (void)e;
    ++entries;
  }
  CHECK(entries == 1);  // no temporary file left
  std::filesystem::remove_all(dir);
}

TEST_CASE("failures say why") {
  std::string error;
  CHECK_FALSE(writeFileAtomically("/nonexistent-dir-btgc/out.xml", "x", error));
  CHECK(error.find("/nonexistent-dir-btgc/out.xml") != std::string::npos);
  std::filesystem::path dir = freshDir("b");
  std::filesystem::create_directories(dir);
  std::string blocker = (dir / "file").string();
  REQUIRE(writeFileAtomically(blocker, "x", error));
  CHECK_FALSE(createDirectories(blocker + "/sub", error));
  CHECK(error.find("cannot create the directory") != std::string::npos);
  std::filesystem::remove_all(dir);
}
