#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <sstream>

#include "compiler/driver/driver.h"

using namespace btgc;
using namespace btgc::driver;

namespace {

// A run of the driver against an in-memory file system over the real one (for the stdlib).
struct Result {
  int code;
  std::string out, err;
};

struct Harness {
  RealFileSystem real;
  OverlayFileSystem fs{&real};
  DriverEnvironment environment;
  Harness() { environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib"; }
  Result run(std::vector<std::string> args) {
    std::ostringstream out, err;
    int code = Run(args, fs, out, err, environment);
    return {code, out.str(), err.str()};
  }
};

constexpr const char* kGoodDomain =
    "domain d;\n"
    "import \"std/manipulation.btg\";\n"
    "action Pick(r: arm, x: block, s: surface) {\n"
    "  pre: HandEmpty(r), On(x, s), Clear(x);\n"
    "  add: Holding(r, x);\n"
    "  del: HandEmpty(r), On(x, s);\n"
    "  policy: top_grasp;\n"
    "}\n";

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("--version prints the project version") {
  Harness h;
  Result r = h.run({"--version"});
  CHECK(r.code == 0);
  CHECK(r.out == std::string("btgc ") + Version() + "\n");
}

TEST_CASE("usage errors exit 2 with the error and a one-line hint on stderr") {
  Harness h;
  for (auto args : std::vector<std::vector<std::string>>{
           {}, {"frobnicate"}, {"check"}, {"check", "--no-such-flag", "a.btg"},
           {"check", "--dump=bytecode", "a.btg"}, {"check", "--diagnostics-format=xml", "a.btg"}}) {
    CAPTURE(args.size());
    Result r = h.run(args);
    CHECK(r.code == static_cast<int>(ExitCode::Usage));
    CHECK(r.out.empty());
    CHECK(lineCount(r.err) == 2);
    CHECK(r.err.find("error: ") != std::string::npos);
    CHECK(r.err.find("\nhint: run 'btgc") != std::string::npos);
  }
  CHECK(h.run({"check"}).err.find("hint: run 'btgc check --help'") != std::string::npos);
}

TEST_CASE("--help lists the commands; a command's help shows its examples") {
  Harness h;
  Result top = h.run({"--help"});
  CHECK(top.code == 0);
  CHECK(top.out.find("check") != std::string::npos);
  CHECK(top.out.find("lint") != std::string::npos);
  CHECK(top.out.find("Exit codes") != std::string::npos);
  Result check = h.run({"check", "--help"});
  CHECK(check.code == 0);
  CHECK(check.out.find("Examples:\n  btgc check examples/blocks.btg") != std::string::npos);
  CHECK(check.out.find("--diagnostics-format") != std::string::npos);
  Result lint = h.run({"lint", "--help"});
  CHECK(lint.out.find("--allow") != std::string::npos);
}

TEST_CASE("lint --allow accepts warning codes and names only") {
  Harness h;
  h.fs.set("/mem/d.btg", kGoodDomain);
  CHECK(h.run({"lint", "--allow", "W999", "/mem/d.btg"}).code == 2);
  CHECK(h.run({"lint", "--allow", "E031", "/mem/d.btg"}).code == 2);
  CHECK(h.run({"lint", "--allow", "W005", "--allow=unused-policy", "/mem/d.btg"}).code == 0);
}

TEST_CASE("--dump cannot share stdout with a machine-readable diagnostics format") {
  Harness h;
  Result r = h.run({"check", "--dump=ast", "--diagnostics-format=json", "/mem/d.btg"});
  CHECK(r.code == 2);
}

TEST_CASE("check: a valid file exits 0 and prints nothing") {
  Harness h;
  h.fs.set("/mem/d.btg", kGoodDomain);
  Result r = h.run({"check", "/mem/d.btg"});
  CHECK(r.err == "");
  CHECK(r.out == "");
  CHECK(r.code == 0);
}

TEST_CASE("check: errors exit 1 and are printed with the path as given") {
  Harness h;
  h.fs.set("/mem/bad.btg", "domain d;\ntype t : nosuch;\n");
  Result r = h.run({"check", "/mem/bad.btg"});
  CHECK(r.code == 1);
  CHECK(startsWith(r.err, "/mem/bad.btg:2:10: error[E031]"));
  Result missing = h.run({"check", "/mem/missing.btg"});
  CHECK(missing.code == 1);
  CHECK(missing.err.find("error[E001]") != std::string::npos);
}

TEST_CASE("check: every file is checked and the worst result decides the exit code") {
  Harness h;
  h.fs.set("/mem/d.btg", kGoodDomain);
  h.fs.set("/mem/bad.btg", "domain d;\ntype t : nosuch;\n");
  CHECK(h.run({"check", "/mem/d.btg", "/mem/d.btg"}).code == 0);
  Result r = h.run({"check", "/mem/bad.btg", "/mem/d.btg", "/mem/bad.btg"});
  CHECK(r.code == 1);
  CHECK(lineCount(r.err) == 6);  // the same error twice: header, source line, carets
}

TEST_CASE("check: json and sarif go to stdout as one document, stderr stays empty") {
  Harness h;
  h.fs.set("/mem/bad.btg", "domain d;\ntype t : nosuch;\n");
  Result json = h.run({"check", "--diagnostics-format=json", "/mem/bad.btg", "/mem/bad.btg"});
  CHECK(json.code == 1);
  CHECK(json.err.empty());
  CHECK(startsWith(json.out, "["));
  CHECK(json.out.find("\"code\": \"E031\"") != std::string::npos);
  Result sarif = h.run({"check", "--diagnostics-format", "sarif", "/mem/bad.btg"});
  CHECK(sarif.code == 1);
  CHECK(sarif.out.find("\"version\": \"2.1.0\"") != std::string::npos);
}

TEST_CASE("check: -I directories are searched for imports, in order") {
  Harness h;
  h.fs.set("/mem/first/lib.btg", "type from_first;\n");
  h.fs.set("/mem/second/lib.btg", "type from_second;\n");
  h.fs.set("/mem/main/d.btg", "domain d;\nimport \"lib.btg\";\ntype x : from_first;\n");
  CHECK(h.run({"check", "/mem/main/d.btg"}).code == 1);  // not found without -I
  CHECK(h.run({"check", "-I", "/mem/first", "-I", "/mem/second", "/mem/main/d.btg"}).code == 0);
  CHECK(h.run({"check", "-I", "/mem/second", "-I", "/mem/first", "/mem/main/d.btg"}).code == 1);
}

TEST_CASE("lint: warnings exit 0, or 1 with --werror; --allow silences them") {
  Harness h;
  h.fs.set("/mem/w.btg", "domain d;\ntype t;\npredicate Lonely(x: t);\n");
  Result plain = h.run({"lint", "/mem/w.btg"});
  CHECK(plain.code == 0);
  CHECK(plain.err.find("warning[W005]") != std::string::npos);
  Result werror = h.run({"lint", "--werror", "/mem/w.btg"});
  CHECK(werror.code == 1);
  CHECK(werror.err.find("error[W005]") != std::string::npos);
  Result allowed = h.run({"lint", "--werror", "--allow", "W005", "/mem/w.btg"});
  CHECK(allowed.err.find("W005") == std::string::npos);
  CHECK(allowed.code == 0);
}

TEST_CASE("a directory given as input is an error in the input, not a crash") {
  Harness h;
  Result r = h.run({"check", BTGC_SOURCE_ROOT});
  CHECK(r.code == 1);
  CHECK(r.err.find("error[E002]") != std::string::npos);
}
