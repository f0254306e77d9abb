#include "compiler/plan/testing/benchmark_domains.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "compiler/plan/testing/domain_builder.h"

namespace btgc::plan::testing {

namespace {

std::string block(int i) { return "b" + std::to_string(i); }

NamedTypes blocks(int n) {
  NamedTypes objects;
  for (int i = 1; i <= n; ++i) objects.push_back({block(i), "block"});
  return objects;
}

void declareFourOp(DomainBuilder& b) {
  b.type("block");
  b.predicate("On", {{"x", "block"}, {"y", "block"}});
  b.predicate("OnTable", {{"x", "block"}});
  b.predicate("Clear", {{"x", "block"}});
  b.predicate("Holding", {{"x", "block"}});
  b.predicate("HandEmpty", {});
  b.action("PickUp", {{"x", "block"}}, "Clear(x), OnTable(x), HandEmpty()", "Holding(x)",
           "Clear(x), OnTable(x), HandEmpty()");
  b.action("PutDown", {{"x", "block"}}, "Holding(x)", "Clear(x), OnTable(x), HandEmpty()",
           "Holding(x)");
  b.action("Stack", {{"x", "block"}, {"y", "block"}}, "Holding(x), Clear(y)",
           "On(x, y), Clear(x), HandEmpty()", "Holding(x), Clear(y)");
  b.action("Unstack", {{"x", "block"}, {"y", "block"}}, "On(x, y), Clear(x), HandEmpty()",
           "Holding(x), Clear(y)", "On(x, y), Clear(x), HandEmpty()");
}

std::string towerGoal(int n) {
  std::string goal;
  for (int i = 1; i < n; ++i) goal += (i > 1 ? ", " : "") + ("On(" + block(i) + ", " + block(i + 1) + ")");
  return goal;
}

}  // namespace

model::Domain blocksFourOpTower(int n) {
  DomainBuilder b("blocks4");
  declareFourOp(b);
  std::string init = "HandEmpty()";
  for (int i = 1; i <= n; ++i) init += ", OnTable(" + block(i) + "), Clear(" + block(i) + ")";
  std::uint32_t set = b.taskSet("Tower", blocks(n), init);
  b.task(set, "tower", towerGoal(n));
  return b.take();
}

model::Domain blocksTwoOpTower(int n) {
  DomainBuilder b("blocks2");
  b.type("surface");
  b.type("block", "surface");
  b.predicate("On", {{"x", "block"}, {"s", "surface"}});
  b.predicate("Holding", {{"x", "block"}});
  b.predicate("HandEmpty", {});
  b.action("PickUp", {{"x", "block"}}, "On(x, table), HandEmpty()", "Holding(x)",
           "On(x, table), HandEmpty()");
  b.action("PutOn", {{"x", "block"}, {"s", "surface"}}, "Holding(x)", "On(x, s), HandEmpty()",
           "Holding(x)");
  NamedTypes objects = blocks(n);
  objects.push_back({"table", "surface"});
  std::string init = "HandEmpty()";
  for (int i = 1; i <= n; ++i) init += ", On(" + block(i) + ", table)";
  std::uint32_t set = b.taskSet("Tower", objects, init);
  b.task(set, "tower", towerGoal(n));
  return b.take();
}

model::Domain blocksRandom(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  // A random arrangement: a random order of blocks cut into towers at random places.
  auto arrangement = [&]() {
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i + 1;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::vector<int>> towers(1);
    for (int i = 0; i < n; ++i) {
      if (!towers.back().empty() && rng() % 3 == 0) towers.emplace_back();
      towers.back().push_back(order[i]);  // bottom first
    }
    return towers;
  };
  DomainBuilder b("blocks_random");
  declareFourOp(b);
  std::string init = "HandEmpty()";
  for (const auto& tower : arrangement()) {
    init += ", OnTable(" + block(tower.front()) + "), Clear(" + block(tower.back()) + ")";
    for (std::size_t i = 1; i < tower.size(); ++i)
      init += ", On(" + block(tower[i]) + ", " + block(tower[i - 1]) + ")";
  }
  std::string goal;
  for (const auto& tower : arrangement())
    for (std::size_t i = 1; i < tower.size(); ++i)
      goal += (goal.empty() ? "" : ", ") + ("On(" + block(tower[i]) + ", " + block(tower[i - 1]) + ")");
  if (goal.empty()) goal = "On(" + block(1) + ", " + block(2) + ")";
  std::uint32_t set = b.taskSet("Random", blocks(n), init);
  b.task(set, "arrange", goal);
  return b.take();
}

model::Domain logistics(const LogisticsSize& size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  DomainBuilder b("logistics");
  b.type("city");
  b.type("location");
  b.type("airport", "location");
  b.type("thing");
  b.type("package", "thing");
  b.type("vehicle", "thing");
  b.type("truck", "vehicle");
  b.type("airplane", "vehicle");
  b.predicate("At", {{"x", "thing"}, {"l", "location"}});
  b.predicate("In", {{"p", "package"}, {"v", "vehicle"}});
  b.predicate("InCity", {{"l", "location"}, {"c", "city"}});
  b.action("Load", {{"p", "package"}, {"v", "vehicle"}, {"l", "location"}},
           "At(p, l), At(v, l)", "In(p, v)", "At(p, l)");
  b.action("Unload", {{"p", "package"}, {"v", "vehicle"}, {"l", "location"}},
           "In(p, v), At(v, l)", "At(p, l)", "In(p, v)");
  b.action("Drive", {{"t", "truck"}, {"from", "location"}, {"to", "location"}, {"c", "city"}},
           "At(t, from), InCity(from, c), InCity(to, c)", "At(t, to)", "At(t, from)");
  b.action("Fly", {{"a", "airplane"}, {"from", "airport"}, {"to", "airport"}}, "At(a, from)",
           "At(a, to)", "At(a, from)");

  NamedTypes objects;
  std::string init;
  auto fact = [&](const std::string& f) { init += (init.empty() ? "" : ", ") + f; };
  std::vector<std::string> locations;
  for (int c = 0; c < size.cities; ++c) {
    std::string city = "c" + std::to_string(c);
    objects.push_back({city, "city"});
    for (int l = 0; l < size.locations_per_city; ++l) {
      std::string loc = city + "l" + std::to_string(l);
      objects.push_back({loc, l == 0 ? "airport" : "location"});
      fact("InCity(" + loc + ", " + city + ")");
      locations.push_back(loc);
    }
    std::string truck = "truck" + std::to_string(c);
    objects.push_back({truck, "truck"});
    fact("At(" + truck + ", " + city + "l" + std::to_string(rng() % size.locations_per_city) + ")");
  }
  for (int a = 0; a < size.airplanes; ++a) {
    std::string plane = "plane" + std::to_string(a);
    objects.push_back({plane, "airplane"});
    fact("At(" + plane + ", c" + std::to_string(rng() % size.cities) + "l0)");
  }
  std::string goal;
  for (int p = 0; p < size.packages; ++p) {
    std::string pkg = "p" + std::to_string(p);
    objects.push_back({pkg, "package"});
    std::size_t from = rng() % locations.size(), to = rng() % locations.size();
    if (to == from) to = (to + 1) % locations.size();
    fact("At(" + pkg + ", " + locations[from] + ")");
    goal += (goal.empty() ? "" : ", ") + ("At(" + pkg + ", " + locations[to] + ")");
  }
  std::uint32_t set = b.taskSet("Logistics", objects, init);
  b.task(set, "deliver", goal);
  return b.take();
}

}  // namespace btgc::plan::testing
