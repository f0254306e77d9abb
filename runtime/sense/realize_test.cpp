#include "runtime/sense/realize.h"

#include <doctest/doctest.h>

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
