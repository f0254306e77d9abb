#include "runtime/sense/realize.h"

#include <doctest/doctest.h>

#include <cmath>

#include "runtime/sense/test_worlds.h"

namespace btgc::sense {
namespace {

using testing::Example;

std::vector<model::GroundLiteral> literals(const Example& e, std::vector<std::string> texts) {
  std::vector<model::GroundLiteral> out;
  for (const std::string& t : texts) out.push_back(e.literal(t));
  return out;
}

bool holds(const Example& e, const PredicateSensor& sensor, const sim::World& w,
           const std::string& text) {
  const model::GroundLiteral lit = e.literal(text);
  return sensor.holds(w, lit.predicate, lit.args).value_or(false);
}

std::string problems(const RealizeResult& r) {
  std::string out;
  for (const std::string& p : r.problems) out += p + "; ";
  return out;
}

TEST_CASE("a block placed on another by a realizer is sensed On it") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  const RealizeResult r = realizeState(*world, sensor, literals(blocks, {"On(a, b)"}));
  CHECK_MESSAGE(r.ok, problems(r));
  CHECK(holds(blocks, sensor, *world, "On(a, b)"));
  CHECK_FALSE(holds(blocks, sensor, *world, "Clear(b)"));
  CHECK_FALSE(holds(blocks, sensor, *world, "On(a, table)"));
}

TEST_CASE("a block put in the hand by a realizer is Holding and not On") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  const RealizeResult r =
      realizeState(*world, sensor, literals(blocks, {"Holding(panda, b)", "not HandEmpty(panda)"}));
  CHECK_MESSAGE(r.ok, problems(r));
  CHECK(holds(blocks, sensor, *world, "Holding(panda, b)"));
  CHECK_FALSE(holds(blocks, sensor, *world, "On(b, table)"));
  CHECK_FALSE(holds(blocks, sensor, *world, "HandEmpty(panda)"));
}

TEST_CASE("a whole tower state, closed world, is set up bottom-up and reads back exactly") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  RealizeOptions options;
  options.closed_world = true;
  options.seed = 3;
  // Listed top-down on purpose: supports must still be placed first.
  const RealizeResult r = realizeState(
      *world, sensor,
      literals(blocks, {"On(c, b)", "On(b, a)", "On(a, table)", "On(d, table)", "Clear(c)",
                        "Clear(d)", "HandEmpty(panda)", "InReach(panda, a)", "InReach(panda, b)",
                        "InReach(panda, c)", "InReach(panda, d)"}),
      options);
  CHECK_MESSAGE(r.ok, problems(r));
  CHECK(holds(blocks, sensor, *world, "On(c, b)"));
  CHECK_FALSE(holds(blocks, sensor, *world, "Clear(a)"));
  CHECK_FALSE(holds(blocks, sensor, *world, "On(c, table)"));
}

TEST_CASE("a surface is cleared by moving what stands on it, and emptied regions stay free") {
  Example cover("cover.btg");
  PredicateSensor sensor(*cover.domain, *cover.set);
  std::unique_ptr<sim::World> world = cover.world();
  REQUIRE(realizeState(*world, sensor, literals(cover, {"On(b, place_a)"})).ok);
  CHECK_FALSE(holds(cover, sensor, *world, "Clear(place_a)"));
  const RealizeResult r = realizeState(*world, sensor, literals(cover, {"Clear(place_a)"}));
  CHECK_MESSAGE(r.ok, problems(r));
  CHECK(holds(cover, sensor, *world, "Clear(place_a)"));
  CHECK(holds(cover, sensor, *world, "Clear(place_b)"));
  CHECK(holds(cover, sensor, *world, "On(b, table)"));
}

TEST_CASE("contradictory literals are reported, not papered over") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  const RealizeResult r =
      realizeState(*world, sensor, literals(blocks, {"Holding(panda, a)", "On(a, b)"}));
  CHECK_FALSE(r.ok);
  CHECK(problems(r).find("a would have to move") != std::string::npos);
}

TEST_CASE("a block with nowhere else to go is stacked on a clear block") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  std::unique_ptr<sim::World> world = blocks.world();
  const RealizeResult r =
      realizeState(*world, sensor, literals(blocks, {"not On(a, table)", "not Holding(panda, a)"}));
  CHECK_MESSAGE(r.ok, problems(r));
  CHECK(holds(blocks, sensor, *world, "On(a, b)"));  // b is the first clear block
}

TEST_CASE("an object is not set up stacked on one much smaller than itself") {
  Example storage("storage.btg");
  PredicateSensor sensor(*storage.domain, *storage.set);
  std::unique_ptr<sim::World> world = storage.world();
  const RealizeResult bin_on_lego =
      realizeState(*world, sensor, literals(storage, {"On(center_big_box, left_lego)"}));
  CHECK_FALSE(bin_on_lego.ok);
  CHECK(problems(bin_on_lego).find("left_lego is too small to carry center_big_box") !=
        std::string::npos);
  world = storage.world();
  const RealizeResult lego_on_lego =
      realizeState(*world, sensor, literals(storage, {"On(right_lego, left_lego)"}));
  CHECK_MESSAGE(lego_on_lego.ok, problems(lego_on_lego));
  CHECK(holds(storage, sensor, *world, "On(right_lego, left_lego)"));
}

TEST_CASE("an object set up on a table keeps off a fixture lying on it") {
  // box_board lies on center_table; a lego set down across the board's edge tilts on it, and
  // its contacts need steps of microseconds (a trial ran 30 times slower than real time).
  Example storage("storage.btg");
  PredicateSensor sensor(*storage.domain, *storage.set);
  int on_board = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::unique_ptr<sim::World> world = storage.world();
    RealizeOptions options;
    options.seed = seed;
    const RealizeResult r =
        realizeState(*world, sensor, literals(storage, {"On(left_lego, center_table)"}), options);
    REQUIRE_MESSAGE(r.ok, problems(r));
    const Eigen::Vector3d lego = world->pose(storage.body("left_lego")).translation();
    const Eigen::Vector3d board = world->pose(storage.body("box_board")).translation();
    const double reach_x = 0.10 + 0.012, reach_y = 0.20 + 0.012;  // half sizes: board + lego
    on_board += std::abs(lego.x() - board.x()) < reach_x && std::abs(lego.y() - board.y()) < reach_y;
  }
  CHECK(on_board == 0);
}

TEST_CASE("an object set up on a device keeps its button free") {
  // The radio's switch is in the middle of its top: a hand picking the soup up from there would
  // press it.
  Example cook("cook_meal.btg");
  PredicateSensor sensor(*cook.domain, *cook.set);
  int set_up = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::unique_ptr<sim::World> world = cook.world();
    RealizeOptions options;
    options.seed = seed;
    const RealizeResult r =
        realizeState(*world, sensor, literals(cook, {"On(soup, radio)"}), options);
    if (!r.ok) continue;
    ++set_up;
    const Eigen::Vector3d soup = world->pose(cook.body("soup")).translation();
    const Eigen::Vector3d button = *world->buttonPoint(cook.body("radio"));
    CHECK(std::hypot(soup.x() - button.x(), soup.y() - button.y()) > 0.035 + 0.015);
  }
  CHECK(set_up >= 10);
}

TEST_CASE("set-ups are reproducible from the seed") {
  Example blocks("blocks.btg");
  PredicateSensor sensor(*blocks.domain, *blocks.set);
  auto place = [&](std::uint64_t seed) {
    std::unique_ptr<sim::World> world = blocks.world();
    RealizeOptions options;
    options.seed = seed;
    const RealizeResult r =
        realizeState(*world, sensor, literals(blocks, {"not InReach(panda, a)"}), options);
    CHECK_MESSAGE(r.ok, problems(r));
    return Eigen::Vector3d(world->pose(blocks.body("a")).translation());
  };
  CHECK(place(5).isApprox(place(5)));
  CHECK_FALSE(place(5).isApprox(place(6)));
}

}  // namespace
}  // namespace btgc::sense
