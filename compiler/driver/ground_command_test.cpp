// `btgc ground` end to end through the driver (symbolic world, fast): the grounded .btg it
// writes, that file checking and grounding again with nothing to do, and the cache of verified
// actions invalidated exactly by the edits that matter.
#include "compiler/driver/ground_command.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/driver/driver.h"
#include "compiler/driver/driver_test_harness.h"

namespace btgc::driver {
namespace {

using testing::DriverHarness;
using testing::readText;

const char* kTower = R"(domain tower;
import "std/manipulation.btg";

action Pick(r: arm, x: block, s: surface) { pre: ?; add: ?; del: ?; policy: top_grasp; }

// Stacking: the model is missing Clear(s).
action Stack(r: arm, x: block, s: block) {
  pre: Holding(r, x);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x), Clear(s);
  policy: place_on;
}

scene table_top {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.1, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, 0, 0.02) mass 0.1kg;
  object c: block = box(4cm, 4cm, 4cm) at (0.45, 0.1, 0.02) mass 0.1kg;
}

tasks Tower in table_top {
  init: HandEmpty(panda), On(a, table), On(b, table), On(c, table), Clear(a), Clear(b), Clear(c);
  task three: goal On(a, b), On(b, c);
}
)";

// "  trials: 20, seed 1" -> 20
int trialsOf(const std::string& report) {
  const std::size_t at = report.find("  trials: ");
  return at == std::string::npos ? -1 : std::stoi(report.substr(at + 10));
}

TEST_CASE("btgc ground writes a grounded .btg that checks and grounds again with no trial") {
  DriverHarness h;
  const std::string dir = "ground_command_test_out";
  std::filesystem::remove_all(dir);
  const std::string input = std::string(BTGC_SOURCE_ROOT) + "/tests/ground_command_test_tower.btg";
  h.fs.set(input, kTower);
  const std::vector<std::string> ground = {"ground", input, "--world", "symbolic", "--no-timings",
                                           "-o", dir};
  REQUIRE(h.run(ground) == 0);
  CAPTURE(h.out);
  CHECK(h.out.find("[cycle 0] Stack: added precondition Clear(s)") != std::string::npos);
  const int first = trialsOf(h.out);
  CHECK(first > 0);

  // The grounded file: holes filled, the defect repaired, imports relative to DIR.
  const std::string grounded = readText(dir + "/ground_command_test_tower.btg");
  CAPTURE(grounded);
  CHECK(grounded.find("action Pick(r: arm, x: block, s: surface) {\n"
                      "  pre: On(x, s), HandEmpty(r), Clear(x);\n"
                      "  add: Holding(r, x);\n"
                      "  del: On(x, s), HandEmpty(r);\n") != std::string::npos);
  CHECK(grounded.find("  pre: Holding(r, x), Clear(s);\n") != std::string::npos);
  CHECK(grounded.find("?") == std::string::npos);
  CHECK(h.run({"check", dir + "/ground_command_test_tower.btg"}) == 0);
  CHECK(h.err.empty());

  // Grounding the grounded file into the same DIR: every action comes from the cache.
  REQUIRE(h.run({"ground", dir + "/ground_command_test_tower.btg", "--world", "symbolic",
                 "--no-timings", "-o", dir}) == 0);
  CHECK(trialsOf(h.out) == 0);
  CHECK(h.out.find("(from cache)") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("the cache: a re-run redoes nothing, an edited policy redoes exactly its actions") {
  DriverHarness h;
  const std::string dir = "ground_command_test_cache";
  std::filesystem::remove_all(dir);
  const std::string input = std::string(BTGC_SOURCE_ROOT) + "/tests/ground_command_test_cache.btg";
  h.fs.set(input, kTower);
  const std::vector<std::string> ground = {"ground", input, "--world", "symbolic", "--no-timings",
                                           "-o", dir};
  REQUIRE(h.run(ground) == 0);
  const int fresh = trialsOf(h.out);
  REQUIRE(h.run(ground) == 0);
  CHECK(trialsOf(h.out) == 0);

  // An edit of place_on (Stack's policy; Pick's is top_grasp) re-verifies Stack only.
  const std::string library = std::string(BTGC_SOURCE_ROOT) + "/stdlib/std/manipulation.btg";
  std::string edited = readText(library);
  const std::string from = "param clearance: length in [0mm, 2cm] = 5mm;";
  REQUIRE(edited.find(from) != std::string::npos);
  edited.replace(edited.find(from), from.size(), "param clearance: length in [0mm, 2cm] = 4mm;");
  h.fs.set(library, edited);
  REQUIRE(h.run(ground) == 0);
  CAPTURE(h.out);
  const int partial = trialsOf(h.out);
  CHECK(partial > 0);
  CHECK(partial < fresh);
  const std::size_t pick = h.out.find("  Pick(");
  const std::size_t stack = h.out.find("  Stack(");
  REQUIRE(pick != std::string::npos);
  REQUIRE(stack != std::string::npos);
  CHECK(h.out.substr(pick, h.out.find('\n', pick) - pick).find("(from cache)") != std::string::npos);
  CHECK(h.out.substr(stack, h.out.find('\n', stack) - stack).find("(from cache)") == std::string::npos);

  // --fresh ignores the cache.
  std::vector<std::string> again = ground;
  again.push_back("--fresh");
  REQUIRE(h.run(again) == 0);
  CHECK(trialsOf(h.out) > partial);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace btgc::driver
