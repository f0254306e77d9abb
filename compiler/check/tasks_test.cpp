#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"

using namespace btgc;
using namespace btgc::testing;

const char* const kScene = R"(
scene table {
  robot panda: arm = urdf("robots/panda.urdf");
  fixture top: surface = box(1m, 1m, 4cm);
  object a: block = box(4cm, 4cm, 4cm) mass 0.1kg;
}
)";

TEST_CASE("a task set's objects are the scene's bodies, then its objects clauses") {
  Checked c = checkText(std::string(kScene) + R"(
tasks T in table {
  objects x, y: block;
  init: HandEmpty(panda), On(a, top), Clear(a), On(x, a);
  task one: goal On(a, x);
  task two: goal Holding(panda, y), not On(x, a);
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  const model::TaskSet& set = d.task_sets[0];
  REQUIRE(set.objects.size() == 5);
  CHECK(d.nameOf(set.objects[3].name) == "x");
  CHECK(set.objects[3].scene_body == model::kNone);
  CHECK(set.objects[2].scene_body == 2);
  CHECK(set.scene == 0);
  CHECK(d.toString(set.init[3], set) == "On(x, a)");
  CHECK(d.toString(set.tasks[1].goal[1], set) == "not On(x, a)");  // goals may use `not`
}

TEST_CASE("a task set without a scene has only symbolic objects") {
  Checked c = checkText("tasks T { objects a, b: block; init: Clear(a); task t: goal On(a, b); }\n");
  REQUIRE(c.hasModel());
  CHECK(c.domain().task_sets[0].scene == model::kNone);
  CHECK(c.domain().task_sets[0].objects.size() == 2);
}

TEST_CASE("an unknown scene is E038 with did-you-mean") {
  Checked c = checkText(std::string(kScene) + "tasks T in tabl { task t: goal Clear(a); }\n");
  INFO(c.dump());
  // `a` is unknown too, since the scene is: one E033, not cascading type errors.
  REQUIRE(c.codes() == std::vector<std::string>{"E038", "E033"});
  CHECK(c.first("E038")->hint == "did you mean 'table'?");
}

TEST_CASE("init and goals: objects (E033), predicates (E032), arity (E041), types (E042)") {
  Checked c = checkText(std::string(kScene) + R"(
tasks T in table {
  init: On(b, top), Onn(a, top), On(a), Holding(a, a);
  task t: goal On(b, top);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E033", "E032", "E041", "E042"});
  const Diagnostic& unknown = *c.first("E033");
  CHECK(unknown.message == "unknown object 'b'");
  CHECK(unknown.hint.find("did you mean 'a'?") == 0);
  CHECK(unknown.notes.size() == 1);  // the goal's use
  CHECK(c.first("E042")->message ==
        "argument 'a' has type 'block', but predicate 'Holding' expects 'arm'");
}

TEST_CASE("init is closed-world: no `not` (E047), no `_` (E046)") {
  Checked c = checkText(std::string(kScene) + "tasks T in table { init: not Clear(a), On(a, _); }\n");
  CHECK(c.codes() == std::vector<std::string>{"E047", "E046"});
  CHECK(c.first("E047")->message == "'not' is not allowed in init");
}

TEST_CASE("task and object names are unique in a task set (E030)") {
  Checked c = checkText(std::string(kScene) +
                        "tasks T in table { objects a: block; task t: goal Clear(a); task t: goal Clear(a); }\n");
  CHECK(c.codes() == std::vector<std::string>{"E030", "E030"});
}
