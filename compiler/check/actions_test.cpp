#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"

using namespace btgc;
using namespace btgc::testing;

const char* const kPolicy = R"(
policy grab(r: arm, x: movable) { open(r); }
)";

TEST_CASE("an action model resolves to parameter terms, constants, wildcards and holes") {
  Checked c = checkText(std::string(kPolicy) + R"(
scene s { fixture table: surface = box(1m, 1m, 4cm); }
action Pick(r: arm, x: block) {
  pre: HandEmpty(r), On(x, table), not Holding(r, x);
  add: ?;
  del: On(x, _);
  policy: grab;
  cost: 2.5;
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  const model::ActionSchema& a = d.actions[0];
  CHECK(d.toString(a.pre.literals[1], a) == "On(x, table)");
  CHECK(a.pre.literals[1].args[1].kind == model::Term::Kind::Constant);
  CHECK(d.toString(a.pre.literals[2], a) == "not Holding(r, x)");
  CHECK(a.add.hole);
  CHECK(a.del.literals[0].args[1].kind == model::Term::Kind::Wildcard);
  CHECK(a.cost == 2.5);
  CHECK(a.policies == std::vector<model::PolicyId>{0});
}

TEST_CASE("literals: unknown predicate (E032), arity (E041), unknown term (E037), types (E042)") {
  Checked c = checkText(R"(
action A(r: arm, x: block) {
  pre: Hold(r, x), On(x), On(x, z);
  add: Holding(x, r);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E032", "E041", "E037", "E042", "E042"});
  CHECK(c.first("E041")->message == "predicate 'On' takes 2 argument(s), 1 given");
  CHECK(c.first("E037")->message == "'z' is not a parameter of action 'A'");
  CHECK(c.first("E042")->message ==
        "argument 'x' has type 'block', but predicate 'Holding' expects 'arm'");
  CHECK(c.first("E042")->notes.at(0).message == "parameter declared here");
}

TEST_CASE("a misspelling with two characters swapped gets its suggestion, once per name") {
  // "Hodling" is one transposition from "Holding" (two edits by Levenshtein, which allows two
  // for a 7-letter name too); "Cl" + "rae" needs the transposition to count as one edit: a
  // 5-letter name allows a single edit.
  Checked c = checkText(R"(
action A(r: arm, x: block) {
  pre: Hodling(r, x), Claer(x);
  add: Hodling(r, x);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E032", "E032"});
  CHECK(c.diagnostics.diagnostics()[0].hint == "did you mean 'Holding'?");
  CHECK(c.diagnostics.diagnostics()[0].notes.size() == 1);  // "also used here": one diagnostic per name
  CHECK(c.diagnostics.diagnostics()[1].hint == "did you mean 'Clear'?");
}

TEST_CASE("a predicate name of another kind says what it is") {
  Checked c = checkText("action A(r: arm) { pre: grasped(r, r); }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E032"});
  CHECK(c.first("E032")->hint == "'grasped' is a sense, not a predicate");
}

TEST_CASE("`_` only in del (E046); `not` only in pre (E047)") {
  Checked c = checkText(R"(
action A(r: arm, x: block) {
  pre: On(x, _);
  add: not Clear(x);
  del: not HandEmpty(r);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E046", "E047", "E047"});
  CHECK(c.first("E047")->message == "'not' is not allowed in add:");
}

TEST_CASE("a literal or a policy given twice is E048; a clause given twice too (parser)") {
  Checked c = checkText(std::string(kPolicy) + R"(
action A(r: arm, x: block) {
  pre: Clear(x), Clear(x);
  pre: HandEmpty(r);
  policy: grab | grab;
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E048", "E048", "E048"});
  CHECK(c.first("E048")->message == "'Clear(x)' appears more than once in action 'A'");
}

TEST_CASE("policies: unknown (E034); bound by name (E039) with compatible types (E042)") {
  Checked c = checkText(std::string(kPolicy) + R"(
action A(r: arm, x: block) { policy: grap; }
action B(r: arm, y: block) { policy: grab; }
action C(r: arm, x: surface) { policy: grab; }
action D(x: block, r: arm, s: surface) { policy: grab; }
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E034", "E039", "E042"});
  CHECK(c.first("E034")->hint == "did you mean 'grab'?");
  CHECK(c.first("E039")->message ==
        "policy template 'grab' needs a parameter 'x', which action 'B' does not have");
  CHECK(c.first("E042")->message ==
        "argument 'x' has type 'surface', but policy template 'grab' expects 'movable'");
}

TEST_CASE("by-name binding maps each policy parameter to the action parameter of that name") {
  Checked c = checkText(std::string(kPolicy) + "action D(x: block, s: surface, r: arm) { policy: grab; }\n");
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  CHECK(d.policyArguments(d.actions[0], d.policies[0]) == std::vector<std::uint32_t>{2, 0});
}

TEST_CASE("a cost must be positive (E051)") {
  Checked c = checkText("action A(r: arm) { cost: 0; }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E051"});
  CHECK(c.first("E051")->message == "the cost of action 'A' must be positive, found 0");
}

TEST_CASE("a term may name an object of a task set's objects clause") {
  Checked c = checkText("tasks T { objects hub: surface; }\naction A(x: block) { pre: On(x, hub); }\n");
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
}
