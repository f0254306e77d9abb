#include "compiler/driver/plan_command.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "compiler/driver/driver.h"

using namespace btgc;
using namespace btgc::driver;

namespace {

struct Result {
  int code;
  std::string out, err;
};

struct PlanHarness {
  RealFileSystem fs;
  DriverEnvironment environment;
  PlanHarness() { environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib"; }
  Result run(std::vector<std::string> args) {
    std::ostringstream out, err;
    int code = Run(args, fs, out, err, environment);
    return {code, out.str(), err.str()};
  }
};

const std::string kBlocks = std::string(BTGC_SOURCE_ROOT) + "/examples/blocks.btg";

}  // namespace

TEST_CASE("btgc plan: every example task set plans, and its trees execute") {
  PlanHarness h;
  for (const char* name : {"cover", "blocks", "pour", "handover", "storage", "tidy_home", "cook_meal"}) {
    CAPTURE(name);
    Result r = h.run({"plan", std::string(BTGC_SOURCE_ROOT) + "/examples/" + name + ".btg",
                      "--all", "--simulate"});
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK(r.out.find("easy:\n") != std::string::npos);
    CHECK(r.out.find("hard:\n") != std::string::npos);
  }
}

TEST_CASE("btgc plan: the format follows -o's extension, and the file is written") {
  PlanHarness h;
  std::string path = (std::filesystem::temp_directory_path() /
                      ("btgc_plan_" + std::to_string(getpid()) + ".xml")).string();
  Result r = h.run({"plan", kBlocks, "--task", "easy", "-o", path});
  REQUIRE(r.code == 0);
  CHECK(r.out.empty());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\" "
                         "main_tree_to_execute=\"easy\">", 0) == 0);
  std::filesystem::remove(path);
}

TEST_CASE("btgc plan: a task in several task sets needs --tasks") {
  PlanHarness h;
  OverlayFileSystem overlay(&h.fs);
  overlay.set("/virtual/two.btg",
              "domain two;\n"
              "import \"std/manipulation.btg\";\n"
              "action Pick(r: arm, x: block, s: surface) {\n"
              "  pre: HandEmpty(r), On(x, s);\n  add: Holding(r, x);\n  del: HandEmpty(r), On(x, s);\n"
              "  policy: top_grasp;\n}\n"
              "tasks A {\n  objects panda: arm;\n  objects t: place;\n  objects a: block;\n"
              "  init: HandEmpty(panda), On(a, t);\n  task grab: goal Holding(panda, a);\n}\n"
              "tasks B {\n  objects panda: arm;\n  objects t: place;\n  objects a: block;\n"
              "  init: HandEmpty(panda), On(a, t);\n  task grab: goal Holding(panda, a);\n}\n");
  std::ostringstream out, err;
  int code = Run({"plan", "/virtual/two.btg", "--task", "grab"}, overlay, out, err, h.environment);
  CHECK(code == static_cast<int>(ExitCode::Usage));
  CHECK(err.str().find("task 'grab' is in the task sets A, B; choose one with --tasks") !=
        std::string::npos);
  std::ostringstream out2, err2;
  code = Run({"plan", "/virtual/two.btg", "--tasks", "B", "--task", "grab", "--tree", "path"},
             overlay, out2, err2, h.environment);
  CHECK(code == 0);
  CHECK(out2.str() == "grab:\nReactiveFallback\n├─ Holding(panda, a)\n└─ ReactiveSequence\n"
                      "   ├─ On(a, t)\n   ├─ HandEmpty(panda)\n   └─ Pick(panda, a, t)\n");
}
