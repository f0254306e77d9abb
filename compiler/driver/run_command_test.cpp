// `btgc run` end to end through the driver: a real example planned and executed in simulation.
#include "compiler/driver/run_command.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/driver/driver.h"
#include "compiler/driver/driver_test_harness.h"

namespace btgc::driver {
namespace {

using testing::DriverHarness;
using testing::readText;

const std::string kBlocks = std::string(BTGC_SOURCE_ROOT) + "/examples/blocks.btg";

TEST_CASE("btgc run plans Blocks' easy goal, executes it in simulation and records a trace") {
  DriverHarness h;
  const std::string trace = "run_command_test_trace.jsonl";
  std::remove(trace.c_str());
  CHECK(h.run({"run", kBlocks, "--task", "easy", "--record", trace}) == 0);
  CAPTURE(h.out);
  CAPTURE(h.err);
  CHECK(h.out.rfind("run Blocks.easy in scene table_top: tree planned, 2 actions", 0) == 0);
  CHECK(h.out.find("start   Pick(panda, a, table) with top_grasp") != std::string::npos);
  CHECK(h.out.find("sensed  On(a, b)") != std::string::npos);
  CHECK(h.out.find("\nSUCCESS after ") != std::string::npos);
  std::ifstream in(trace);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  CHECK(header.rfind("{\"trace\":\"btgc\",\"version\":1,\"nodes\":[", 0) == 0);
  CHECK(first.rfind("{\"tick\":1,\"time\":0.0,\"root\":\"RUNNING\"", 0) == 0);
  CHECK(first.find("\"objects\":{\"a\":[") != std::string::npos);
  std::remove(trace.c_str());
}

TEST_CASE("btgc run executes a tree that btgc plan wrote as BT.CPP XML") {
  DriverHarness h;
  const std::string xml = "run_command_test_easy.xml";
  REQUIRE(h.run({"plan", kBlocks, "--task", "easy", "--format", "xml", "-o", xml}) == 0);
  CHECK(h.run({"run", kBlocks, "--task", "easy", "--tree", xml}) == 0);
  CHECK(h.out.find("tree read from " + xml) != std::string::npos);
  CHECK(h.out.find("\nSUCCESS after ") != std::string::npos);
  std::remove(xml.c_str());
}

TEST_CASE("a scene that contradicts init is set up to match it before the run") {
  DriverHarness h;
  // Block a starts on top of b, while init says On(a, table) and Clear(b).
  std::string text = readText(kBlocks);
  const std::string from = "at (0.45, -0.15, 0.02) mass 0.1kg color red";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "at (0.45, -0.05, 0.061) mass 0.1kg color red");
  const std::string file = std::string(BTGC_SOURCE_ROOT) + "/examples/misplaced_blocks.btg";
  h.fs.set(file, text);
  CHECK(h.run({"run", file, "--task", "easy", "--seed", "4"}) == 0);
  CAPTURE(h.out);
  CHECK(h.out.find("note: the scene does not show 2 init literal(s); set up to match init\n") !=
        std::string::npos);
  CHECK(h.out.find("state   Clear(b), On(a, table)") != std::string::npos);
  CHECK(h.out.find("\nSUCCESS after ") != std::string::npos);
}

TEST_CASE("btgc run stops at the time limit with exit code 4") {
  DriverHarness h;
  CHECK(h.run({"run", kBlocks, "--task", "easy", "--max-time", "2"}) == 4);
  CHECK(h.out.find("FAILURE after 2.00 s of simulated time") != std::string::npos);
  CHECK(h.out.find("the time limit of 2 s passed; goal not reached: On(a, b)") !=
        std::string::npos);
}

TEST_CASE("btgc run rejects a bad time limit and an unknown task as usage errors") {
  DriverHarness h;
  CHECK(h.run({"run", kBlocks, "--task", "easy", "--max-time", "0"}) == 2);
  CHECK(h.run({"run", kBlocks, "--task", "impossible"}) == 2);
  CHECK(h.err.find("no task 'impossible'; the tasks are Blocks.easy, Blocks.medium, Blocks.hard") !=
        std::string::npos);
}

TEST_CASE("btgc run --system executes a grounded system: its .btg, trees and chosen policies") {
  DriverHarness h;
  const std::string dir = "run_command_test_system";
  const std::string holes = std::string(BTGC_SOURCE_ROOT) + "/examples/blocks_holes.btg";
  // Grounded in the symbolic tabletop to keep the test fast (runtime/trial grounds Blocks in
  // Simbody); the run itself is in the simulation.
  REQUIRE(h.run({"ground", holes, "-o", dir, "--quiet", "--world", "symbolic", "--fresh"}) == 0);
  CHECK(h.run({"run", "--system", dir + "/system.json", "--task", "medium"}) == 0);
  CAPTURE(h.out);
  CAPTURE(h.err);
  CHECK(h.out.find("tree read from " + dir + "/trees/") != std::string::npos);
  CHECK(h.out.find("\nSUCCESS after ") != std::string::npos);

  // What is wrong with the system file is said, as a usage error.
  h.fs.set(dir + "/broken.json", "{\"format\": \"something else\"}");
  CHECK(h.run({"run", "--system", dir + "/broken.json", "--task", "medium"}) == 2);
  CHECK(h.err.find("not a grounded system") != std::string::npos);
  CHECK(h.run({"run", holes, "--system", dir + "/system.json", "--task", "medium"}) == 2);
  CHECK(h.err.find("give FILE or --system, not both") != std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btgc::driver
