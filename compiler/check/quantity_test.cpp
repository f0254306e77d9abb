#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"
#include "compiler/check/quantity.h"

using namespace btgc;
using namespace btgc::testing;

TEST_CASE("units convert to SI") {
  auto si = [](const char* unit) { return check::findUnit(unit)->to_si; };
  CHECK(si("m") == 1.0);
  CHECK(si("cm") == doctest::Approx(0.01));
  CHECK(si("mm") == doctest::Approx(0.001));
  CHECK(si("deg") == doctest::Approx(3.14159265358979 / 180));
  CHECK(si("rad") == 1.0);
  CHECK(si("g") == doctest::Approx(0.001));
  CHECK(si("ms") == doctest::Approx(0.001));
  CHECK(check::findUnit("kg")->kind == model::ValueKind::Mass);
  CHECK(check::findUnit("s")->kind == model::ValueKind::Duration);
  CHECK(check::findUnit("inch") == nullptr);
}

TEST_CASE("quantities in a policy are stored in SI: 10cm is 0.1") {
  Checked c = checkText(R"(
policy p(r: arm) {
  param d: length in [10cm, 500mm] = 0.2m;
  param a: angle in {0deg, 180deg};
  param t: duration in [250ms, 2s];
  param w: mass = 50g;
  param k: scalar in [-1, 1];
  lift(r, d);
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const auto& h = c.domain().policies[0].hyperparams;
  CHECK(h[0].range->first == doctest::Approx(0.1));
  CHECK(h[0].range->second == doctest::Approx(0.5));
  CHECK(h[0].default_value == doctest::Approx(0.2));
  CHECK(h[1].choices[1] == doctest::Approx(3.14159265358979));
  CHECK(h[1].default_value == 0);                      // the first choice
  CHECK(h[2].default_value == doctest::Approx(1.125));  // the range midpoint
  CHECK(h[3].default_value == doctest::Approx(0.05));
  CHECK(h[4].range->first == -1);
}

TEST_CASE("an unknown unit is E043 at the unit, with did-you-mean") {
  Checked c = checkText("policy p(r: arm) { param d: length in [4cn, 20cm]; }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E043"});
  const Diagnostic& d = *c.first("E043");
  CHECK(d.message == "unknown unit 'cn'");
  CHECK(c.at(d) == "cn");
  CHECK(d.hint == "did you mean 'cm'?");
  CHECK(d.fixes.at(0).replacement == "cm");
}

TEST_CASE("a unit of the wrong kind is E044") {
  Checked c = checkText("policy p(r: arm) { param d: length in [4deg, 20cm]; param k: scalar = 2s; }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E044", "E044"});
  CHECK(c.first("E044")->message == "expected a length, found an angle");
}

TEST_CASE("a range bound must be a constant") {
  Checked c = checkText("policy p(r: arm) { param d: length in [r, 20cm]; }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E044"});
  CHECK(c.first("E044")->message == "expected a length, found a name");
}
