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
