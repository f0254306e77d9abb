#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"

using namespace btgc;
using namespace btgc::testing;

TEST_CASE("a well-formed policy template resolves every expression") {
  Checked c = checkText(R"(
policy grasp(r: arm, x: movable) {
  param approach: length in [4cm, 20cm] = 10cm;
  param yaw: angle in {0deg, 90deg};
  open(r);
  reach(r, above(x.grasp, approach), yaw);
  reach(r, (0.1m, 0, -0.05), -90deg);
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const model::PolicyTemplate& p = c.domain().policies[0];
  REQUIRE(p.steps.size() == 3);
  const model::PolicyExpr& target = p.steps[1].args[1];
  CHECK(target.kind == model::PolicyExpr::Kind::Call);
  CHECK(target.result == model::ValueKind::Point);
  CHECK(target.args[0].kind == model::PolicyExpr::Kind::Keypoint);
  CHECK(target.args[0].index == 1);
  CHECK(c.domain().nameOf(target.args[0].keypoint) == "grasp");
  CHECK(target.args[1].kind == model::PolicyExpr::Kind::HyperParam);
  const model::PolicyExpr& tuple = p.steps[2].args[1];
  CHECK(tuple.kind == model::PolicyExpr::Kind::Tuple);
  CHECK(tuple.args[2].value == doctest::Approx(-0.05));
  CHECK(p.steps[2].args[2].value == doctest::Approx(-3.14159265358979 / 2));
  CHECK(c.domain().bare_numbers.empty());  // bare numbers inside a point are metres
}

TEST_CASE("steps call declared primitives (E035) with the right arity (E041)") {
  Checked c = checkText(R"(
policy p(r: arm) {
  opn(r);
  open(r, r);
  opn(r);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E035", "E041"});
  CHECK(c.first("E035")->hint == "did you mean 'open'?");
  CHECK(c.first("E035")->notes.size() == 1);  // the second use
  CHECK(c.first("E041")->message == "primitive 'open' takes 1 argument(s), 2 given");
}

TEST_CASE("arguments are checked: objects by type, values by kind (E042)") {
  Checked c = checkText(R"(
type cup : movable;
policy p(r: arm, x: movable, s: surface) {
  param d: length = 5cm;
  open(x);
  lift(r, x.grasp);
  reach(r, d, 0deg);
  reach(r, s, 0deg);
  reach(s, x.top, 0deg);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E042", "E042", "E042", "E042", "E042"});
  CHECK(c.first("E042")->message ==
        "argument 'x' has type 'movable', but primitive 'open' expects 'arm'");
  std::vector<std::string> messages;
  for (const Diagnostic& d : c.diagnostics.diagnostics()) messages.push_back(d.message);
  CHECK(messages[1] == "argument 'x.grasp' has type 'point', but primitive 'lift' expects 'length'");
  CHECK(messages[2] == "argument 'd' has type 'length', but primitive 'reach' expects 'point'");
}

TEST_CASE("a literal quantity of the wrong kind is E044") {
  Checked c = checkText("policy p(r: arm) { lift(r, 90deg); reach(r, 3, 0deg); }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E044", "E044"});
  CHECK(c.first("E044")->message == "expected a length, found an angle");
  CHECK(c.diagnostics.diagnostics()[1].message == "expected a point, found a number");
}

TEST_CASE("names in a policy are its parameters (E037), and keypoints belong to objects") {
  Checked c = checkText(R"(
policy p(r: arm, x: movable) {
  param d: length = 5cm;
  lift(r, dd);
  reach(r, y.grasp, 0deg);
  reach(r, d.top, 0deg);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E037", "E037", "E042"});
  CHECK(c.first("E037")->message == "'dd' is not a parameter of policy template 'p'");
  CHECK(c.first("E037")->hint == "did you mean 'd'?");
  CHECK(c.first("E042")->message ==
        "argument 'd' has type 'length', but a keypoint access expects 'object'");
}

TEST_CASE("value primitives are not steps (E053); action primitives have no value (E052)") {
  Checked c = checkText(R"(
policy p(r: arm, x: movable) {
  above(x.grasp, 1cm);
  reach(r, open(r), 0deg);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E053", "E052"});
  CHECK(c.first("E053")->message ==
        "primitive 'above' computes a point and does nothing on its own; it cannot be a policy step");
  CHECK(c.first("E052")->message == "primitive 'open' returns no value; only a policy step can call it");
}

TEST_CASE("hyperparameters: kind (E050), default in range (E045), some value (E058)") {
  Checked c = checkText(R"(
policy p(r: arm) {
  param a: point = 1;
  param b: length in [1cm, 2cm] = 3cm;
  param c: angle in {0deg, 90deg} = 45deg;
  param d: length in [1cm, 2cm] = 2cm;
  param e: length;
  param f: blok;
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E050", "E045", "E045", "E058", "E031"});
  CHECK(c.first("E050")->message == "'point' is not a valid kind for hyperparameter 'a'");
  CHECK(c.first("E045")->message == "default 3cm of 'b' is outside its range [1cm, 2cm]");
  CHECK(c.diagnostics.diagnostics()[2].message ==
        "default 45deg of 'c' is outside its range {0deg, 90deg}");
  CHECK(c.first("E058")->message ==
        "hyperparameter 'e' has no value: give a range, a set of choices or a default");
}

TEST_CASE("uses of a hyperparameter whose kind is wrong are not reported again") {
  Checked c = checkText("policy p(r: arm) { param d: lenght = 1cm; lift(r, d); reach(r, d, d); }\n");
  INFO(c.dump());
  CHECK(c.codes() == std::vector<std::string>{"E031"});
}

TEST_CASE("an empty range is not E045: lint reports it (W009)") {
  Checked c = checkText("policy p(r: arm) { param d: length in [5cm, 1cm] = 2cm; }\n");
  CHECK(c.diagnostics.diagnostics().empty());
}

TEST_CASE("parameter names are unique across object parameters and hyperparameters") {
  Checked c = checkText("policy p(r: arm) { param r: length = 1cm; param d: length = 1cm; param d: angle = 0deg; }\n");
  CHECK(c.codes() == std::vector<std::string>{"E030", "E030"});
}

TEST_CASE("bare numbers where a unit is expected are recorded for lint, 0 is fine") {
  Checked c = checkText(R"(
policy p(r: arm) {
  param d: length in [0, 0.2] = 0.1;
  param k: scalar in [0, 3];
  lift(r, 0.05);
  reach(r, (0.1, 0, 0), 1.5);
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const auto& bare = c.domain().bare_numbers;
  REQUIRE(bare.size() == 4);  // 0.2, 0.1, 0.05 (lengths) and 1.5 (an angle)
  CHECK(bare[0].value == doctest::Approx(0.2));
  CHECK(bare[3].expected == model::ValueKind::Angle);
  CHECK(c.domain().policies[0].steps[0].args[1].quantity == model::ValueKind::Length);
}
