#include "compiler/plan/subsumption_index.h"

#include <doctest/doctest.h>

#include <random>

using namespace btgc::plan;

namespace {
FactSet setOf(std::vector<FactId> facts) { return FactSet(200, facts); }
}  // namespace

TEST_CASE("finds a stored subset and nothing else") {
  SubsumptionIndex index;
  index.insert({1, 5, 9}, 3);
  index.insert({2, 5}, 4);
  CHECK(index.containsSubsetOf(setOf({1, 5, 9}).data()));
  CHECK(index.containsSubsetOf(setOf({0, 1, 5, 7, 9}).data()));
  CHECK(index.containsSubsetOf(setOf({2, 5, 150}).data()));
  CHECK_FALSE(index.containsSubsetOf(setOf({1, 5}).data()));
  CHECK_FALSE(index.containsSubsetOf(setOf({2, 9}).data()));
  CHECK(index.sets() == 2);
}

TEST_CASE("the cost bound ignores costlier sets") {
  SubsumptionIndex index;
  index.insert({1, 2}, 5);
  CHECK_FALSE(index.containsSubsetOf(setOf({1, 2, 3}).data(), 4));
  CHECK(index.containsSubsetOf(setOf({1, 2, 3}).data(), 5));
  index.insert({1, 2}, 2);  // the same set again, cheaper
  CHECK(index.containsSubsetOf(setOf({1, 2, 3}).data(), 2));
  CHECK(index.sets() == 1);
}

TEST_CASE("the empty set subsumes everything") {
  SubsumptionIndex index;
  CHECK_FALSE(index.containsSubsetOf(setOf({}).data()));
  index.insert({}, 0);
  CHECK(index.containsSubsetOf(setOf({}).data()));
  CHECK(index.containsSubsetOf(setOf({4}).data()));
}

TEST_CASE("agrees with a linear scan on random sets") {
  std::mt19937 rng(7);
  for (int round = 0; round < 50; ++round) {
    SubsumptionIndex index;
    std::vector<std::pair<FactSet, double>> stored;
    for (int i = 0; i < 40; ++i) {
      std::vector<FactId> facts;
      for (FactId f = 0; f < 24; ++f)
        if (rng() % 5 == 0) facts.push_back(f);
      double g = rng() % 6;
      index.insert(facts, g);
      stored.push_back({FactSet(24, facts), g});
    }
    for (int q = 0; q < 40; ++q) {
      FactSet query(24);
      for (FactId f = 0; f < 24; ++f)
        if (rng() % 2 == 0) query.insert(f);
      double bound = rng() % 7;
      bool expected = false;
      for (const auto& [s, g] : stored) expected |= g <= bound && s.isSubsetOf(query);
      CHECK(index.containsSubsetOf(query.data(), bound) == expected);
    }
  }
}

TEST_CASE("a trie order and costs kept or not agree with a linear scan") {
  std::mt19937 rng(11);
  for (int round = 0; round < 60; ++round) {
    // Facts beyond one word, a random trie order, and runs long enough to span 64 edges.
    const FactId facts = 150;
    std::vector<std::uint32_t> rank(facts);
    for (auto& r : rank) r = rng() % 40;
    bool costs = round % 2 == 0;
    SubsumptionIndex index(rank, costs);
    std::vector<std::pair<FactSet, double>> stored;
    double max_g = 0;
    for (int i = 0; i < 200; ++i) {
      std::vector<FactId> set;
      for (FactId f = 0; f < facts; ++f)
        if (rng() % 30 == 0) set.push_back(f);
      double g = (rng() % 20) * 0.25;  // not integers, but exact as floats
      index.insert(set, g);
      stored.push_back({FactSet(facts, set), g});
      max_g = std::max(max_g, g);
    }
    for (int q = 0; q < 100; ++q) {
      FactSet query(facts);
      for (FactId f = 0; f < facts; ++f)
        if (rng() % 3 == 0) query.insert(f);
      double bound = q % 4 == 0 ? SubsumptionIndex::kAnyCost : (rng() % 20) * 0.25;
      bool expected = false;
      for (const auto& [s, g] : stored) expected |= g <= bound && s.isSubsetOf(query);
      bool found = index.containsSubsetOf(query.data(), bound);
      if (costs || bound >= max_g) CHECK(found == expected);
      else CHECK_FALSE(found);  // without costs a bound below a stored g is answered "no"
    }
  }
}

TEST_CASE("sets grow runs of edges past their first capacity") {
  SubsumptionIndex index;
  for (FactId f = 0; f < 100; ++f) index.insert({f, 100 + f}, 1);  // 100 children of the root
  CHECK(index.sets() == 100);
  for (FactId f = 0; f < 100; ++f) {
    CHECK(index.containsSubsetOf(setOf({f, 100 + f}).data()));
    CHECK_FALSE(index.containsSubsetOf(setOf({f, 100 + (f + 1) % 100}).data()));
  }
}

TEST_CASE("a cost that is no float is rounded towards pruning less") {
  SubsumptionIndex index({}, true);
  index.insert({1, 2}, 0.1);
  index.insert({7}, 5);  // so that bounds below 5 take the path that reads costs
  CHECK_FALSE(index.containsSubsetOf(setOf({1, 2, 3}).data(), 0.0999999));
  CHECK(index.containsSubsetOf(setOf({1, 2, 3}).data(), 0.1000001));
}
