// `btgc run` end to end through the driver: a real example planned and executed in simulation.
#include "compiler/driver/run_command.h"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "compiler/driver/driver.h"

namespace btgc::driver {
namespace {

struct RunHarness {
  RealFileSystem fs;
  DriverEnvironment environment;
  std::string out, err;
  RunHarness() { environment.stdlib_override = std::string(BTGC_SOURCE_ROOT) + "/stdlib"; }
  int run(std::vector<std::string> args) {
    std::ostringstream o, e;
    const int code = Run(args, fs, o, e, environment);
    out = o.str();
    err = e.str();
    return code;
  }
};

const std::string kBlocks = std::string(BTGC_SOURCE_ROOT) + "/examples/blocks.btg";

TEST_CASE("btgc run plans Blocks' easy goal, executes it in simulation and records a trace") {
  RunHarness h;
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

TEST_CASE("btgc run stops at the time limit with exit code 4") {
  RunHarness h;
  CHECK(h.run({"run", kBlocks, "--task", "easy", "--max-time", "2"}) == 4);
  CHECK(h.out.find("FAILURE after 2.00 s of simulated time") != std::string::npos);
  CHECK(h.out.find("the time limit of 2 s passed; goal not reached: On(a, b)") !=
        std::string::npos);
}

TEST_CASE("btgc run rejects a bad time limit and an unknown task as usage errors") {
  RunHarness h;
  CHECK(h.run({"run", kBlocks, "--task", "easy", "--max-time", "0"}) == 2);
  CHECK(h.run({"run", kBlocks, "--task", "impossible"}) == 2);
  CHECK(h.err.find("no task 'impossible'; the tasks are Blocks.easy, Blocks.medium, Blocks.hard") !=
        std::string::npos);
}

}  // namespace
}  // namespace btgc::driver
