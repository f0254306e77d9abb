// Parameterised planning domains for tests and benchmarks, built in code (no front end).
#pragma once

#include <cstdint>

#include "compiler/model/domain.h"

namespace btgc::plan::testing {

// Classic 4-operator blocks world (pick-up, put-down, stack, unstack over On, OnTable, Clear,
// Holding, HandEmpty). One task set "Tower" with n blocks b1..bn on the table and one task
// "tower": b1 on b2 on ... on bn.
model::Domain blocksFourOpTower(int n);

// The 2-operator model of the CABTO reference library: PickUp(x) from the table and PutOn(x, y)
// onto a block or the table, over On, Holding, HandEmpty (no Clear). Same tower task.
model::Domain blocksTwoOpTower(int n);

// 4-operator blocks world from random initial towers to random goal towers (goal: the On facts
// of the goal towers). Deterministic for a seed.
model::Domain blocksRandom(int n, std::uint64_t seed);

// Logistics: packages moved between locations of several cities by trucks (within a city) and
// airplanes (between airports). Deterministic for a seed. One task delivering `packages`.
struct LogisticsSize {
  int cities = 4;
  int locations_per_city = 3;  // the first one of each city is its airport
  int airplanes = 2;
  int packages = 4;
};
model::Domain logistics(const LogisticsSize& size, std::uint64_t seed);

}  // namespace btgc::plan::testing
