// btgc fmt and btgc lsp through the driver: modes, exit codes, files left alone on errors.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/driver/driver.h"
#include "compiler/driver/lsp_command.h"

using namespace btgc;
using namespace btgc::driver;

namespace {

struct FmtHarness {
  RealFileSystem real;
  OverlayFileSystem fs{&real};
  DriverEnvironment environment;
  FmtHarness() { environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib"; }
  struct Result {
    int code;
    std::string out, err;
  };
  Result run(std::vector<std::string> args) {
    std::ostringstream out, err;
    int code = Run(args, fs, out, err, environment);
    return {code, out.str(), err.str()};
  }
};

constexpr const char* kMessy = "domain d;type a ;\ntype b:a;\n";
constexpr const char* kFormatted = "domain d;\ntype a;\ntype b : a;\n";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("btgc fmt prints the formatted text") {
  FmtHarness h;
  h.fs.set("/virtual/messy.btg", kMessy);
  auto r = h.run({"fmt", "/virtual/messy.btg"});
  CHECK(r.code == 0);
  CHECK(r.out == kFormatted);
  CHECK(r.err.empty());
}

TEST_CASE("btgc fmt --check: a diff and exit 1 only when a file is not formatted") {
  FmtHarness h;
  h.fs.set("/virtual/messy.btg", kMessy);
  h.fs.set("/virtual/tidy.btg", kFormatted);
  auto tidy = h.run({"fmt", "--check", "/virtual/tidy.btg"});
  CHECK(tidy.code == 0);
  CHECK(tidy.out.empty());
  auto messy = h.run({"fmt", "--check", "/virtual/tidy.btg", "/virtual/messy.btg"});
  CHECK(messy.code == 1);
  CHECK(messy.out.find("--- a//virtual/messy.btg\n+++ b//virtual/messy.btg\n@@ -1,2 +1,3 @@\n") == 0);
  CHECK(messy.out.find("+type b : a;\n") != std::string::npos);
}

TEST_CASE("btgc fmt --write rewrites only files that change, and never one with syntax errors") {
  FmtHarness h;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "btgc_fmt_command_test";
  std::filesystem::create_directories(dir);
  const std::string messy = (dir / "messy.btg").string(), broken = (dir / "broken.btg").string();
  std::ofstream(messy) << kMessy;
  std::ofstream(broken) << "type a\ntype  b;\n";
  auto r = h.run({"fmt", "--write", messy, broken});
  CHECK(r.code == 1);  // broken.btg has a syntax error
  CHECK(r.err.find("error[E013]") != std::string::npos);
  CHECK(readFile(messy) == kFormatted);
  CHECK(readFile(broken) == "type a\ntype  b;\n");
  CHECK(h.run({"fmt", "--check", messy}).code == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("btgc fmt: unreadable files and bad flags") {
  FmtHarness h;
  auto missing = h.run({"fmt", "/virtual/none.btg"});
  CHECK(missing.code == 1);
  CHECK(missing.err.find("error[E001]") != std::string::npos);
  h.fs.set("/virtual/tidy.btg", kFormatted);
  CHECK(h.run({"fmt", "--check", "--write", "/virtual/tidy.btg"}).code == 2);
  CHECK(h.run({"fmt", "--max-width", "5", "/virtual/tidy.btg"}).code == 2);
}

TEST_CASE("btgc lsp serves a session on its streams and exits 0 after shutdown") {
  FmtHarness h;
  auto frame = [](const std::string& body) {
    return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  };
  std::istringstream in(frame(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{}})") +
                        frame(R"({"jsonrpc":"2.0","id":2,"method":"shutdown"})") +
                        frame(R"({"jsonrpc":"2.0","method":"exit"})"));
  std::ostringstream out, err;
  DriverContext context{h.fs, out, err, h.environment};
  CHECK(RunLspOn(LspCommandOptions{}, context, in, out) == 0);
  CHECK(out.str().find("Content-Length: ") == 0);
  CHECK(out.str().find(R"("serverInfo":{"name":"btgc")") != std::string::npos);
  CHECK(out.str().find(R"({"id":2,"jsonrpc":"2.0","result":null})") != std::string::npos);
  CHECK(err.str().empty());

  std::istringstream no_shutdown(frame(R"({"jsonrpc":"2.0","method":"exit"})"));
  std::ostringstream out2;
  CHECK(RunLspOn(LspCommandOptions{}, context, no_shutdown, out2) == 1);
}
