#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"

using namespace btgc;
using namespace btgc::testing;

TEST_CASE("an unknown parent type is E031 with did-you-mean and a fix") {
  Checked c = checkText("type cube : blok;\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E031"});
  const Diagnostic& d = *c.first("E031");
  CHECK(d.message == "unknown type 'blok'");
  CHECK(d.hint == "did you mean 'block'?");
  REQUIRE(d.fixes.size() == 1);
  CHECK(c.at(d) == "blok");
  CHECK(d.fixes[0].span == d.span);
  CHECK(d.fixes[0].replacement == "block");
}

TEST_CASE("a name of another kind gets a hint saying what it is") {
  Checked c = checkText("action A(x: On) { }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E031"});
  CHECK(c.first("E031")->hint == "'On' is a predicate, not a type");
}

TEST_CASE("an inheritance cycle is E040 once, with the chain") {
  Checked c = checkText("type p : q;\ntype q : r;\ntype r : p;\ntype s : q;\n"
                        "action A(x: s, y: p) { pre: Clear(x), Clear(y); }\n");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E040"});  // no type errors from the broken types
  CHECK(c.first("E040")->message == "type 'p' inherits from itself: p -> q -> r -> p");
  CHECK(c.at(*c.first("E040")) == "q");
}

TEST_CASE("a type that is its own parent is a cycle") {
  Checked c = checkText("type loop : loop;\n");
  CHECK(c.codes() == std::vector<std::string>{"E040"});
}

TEST_CASE("keypoints: repeated names are E030; inherited ones are visible") {
  Checked c = checkText("type mug : movable keypoints(handle, handle);\n");
  CHECK(c.codes() == std::vector<std::string>{"E030"});
  Checked ok = checkText("type mug : movable keypoints(handle);\n");
  REQUIRE(ok.hasModel());
  const model::Domain& d = ok.domain();
  CHECK(d.hasKeypoint(*d.findType("mug"), d.symbols.find("grasp")));
  CHECK(d.hasKeypoint(*d.findType("mug"), d.symbols.find("top")));
}

TEST_CASE("several types in one declaration share parent and keypoints") {
  Checked c = checkText("type cup, bowl : movable keypoints(rim);\n");
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  model::TypeId cup = *d.findType("cup"), bowl = *d.findType("bowl");
  CHECK(d.isSubtype(cup, *d.findType("movable")));
  CHECK(d.isSubtype(bowl, *d.findType("movable")));
  CHECK(d.hasKeypoint(bowl, d.symbols.find("rim")));
}

TEST_CASE("value kinds are not object types (E049), except for primitives") {
  Checked c = checkText("predicate Far(x: length);\nsense s(x: point);\ntype t : angle;\n"
                        "primitive ok(x: arm, d: length, p: point, s: string, k: scalar);\n");
  INFO(c.dump());
  CHECK(c.codes() == std::vector<std::string>{"E049", "E049", "E049"});
  CHECK(c.first("E049")->message == "'length' is a value kind, not an object type");
}

TEST_CASE("a primitive's result must be a value kind (E050)") {
  Checked c = checkText("primitive grab(r: arm) -> block;\nprimitive far(r: arm) -> lenght;\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E050", "E031"});
  CHECK(c.first("E050")->message ==
        "'block' is not a valid kind for the result of primitive 'grab'");
  CHECK(c.first("E031")->hint == "did you mean 'length'?");
}

TEST_CASE("a primitive parameter of unknown type suggests value kinds too") {
  Checked c = checkText("primitive tilt(r: arm, a: angl);\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E031"});
  CHECK(c.first("E031")->hint == "did you mean 'angle'?");
}

TEST_CASE("sense bindings: the sense exists (E036), arity (E041), own parameters (E037), types (E042)") {
  Checked c = checkText(R"(
predicate P1(x: movable) sense restng_on(x);
predicate P2(x: movable, s: surface) sense resting_on(x);
predicate P3(x: movable, s: surface) sense resting_on(x, t);
predicate P4(x: surface, s: surface) sense resting_on(x, s);
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E036", "E041", "E037", "E042"});
  CHECK(c.first("E036")->hint == "did you mean 'resting_on'?");
  CHECK(c.first("E041")->message == "sense 'resting_on' takes 2 argument(s), 1 given");
  CHECK(c.first("E037")->message == "'t' is not a parameter of predicate 'P3'");
  CHECK(c.first("E042")->message ==
        "argument 'x' has type 'surface', but sense 'resting_on' expects 'movable'");
}

TEST_CASE("a predicate's sense binding may reorder its parameters") {
  Checked c = checkText("predicate Under(s: surface, x: movable) sense resting_on(x, s);\n");
  REQUIRE(c.hasModel());
  const model::Predicate& p = c.domain().predicates[*c.domain().findPredicate("Under")];
  CHECK(p.sense->args == std::vector<std::uint32_t>{1, 0});
}

TEST_CASE("repeated parameter names are E030") {
  Checked c = checkText("predicate Two(x: block, x: block);\n");
  CHECK(c.codes() == std::vector<std::string>{"E030"});
  CHECK(c.first("E030")->message == "parameter 'x' is already declared");
}

TEST_CASE("a misspelled parent of a multi-name type declaration is reported once") {
  Checked c = checkText("type cup, bowl : movabl keypoints(rim, rim);\n");
  CHECK(c.codes() == std::vector<std::string>{"E031", "E030"});
}
