#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "compiler/check/check_test_util.h"
#include "compiler/model/domain.h"

using namespace btgc;
using namespace btgc::testing;

TEST_CASE("the standard library checks clean") {
  Checked c = checkRepoFile("stdlib/std/manipulation.btg");
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  CHECK(d.nameOf(d.name) == "manipulation");  // no `domain` line: the file's stem
  CHECK(d.types.size() == 7);                  // object + 6 declared
  CHECK(d.predicates.size() == 5);
  CHECK(d.policies.size() == 2);
  model::TypeId block = *d.findType("block"), surface = *d.findType("surface");
  CHECK(d.isSubtype(block, *d.findType("movable")));
  CHECK(d.isSubtype(block, surface));
  CHECK_FALSE(d.isSubtype(*d.findType("arm"), surface));
  CHECK(d.hasKeypoint(block, d.symbols.find("top")));  // inherited from surface

  const model::PolicyTemplate& top = d.policies[*d.findPolicy("top_grasp")];
  REQUIRE(top.hyperparams.size() == 2);
  CHECK(top.hyperparams[0].range->first == doctest::Approx(0.04));
  CHECK(top.hyperparams[0].range->second == doctest::Approx(0.2));
  CHECK(top.hyperparams[0].default_value == doctest::Approx(0.1));  // 10cm
  CHECK(top.hyperparams[1].choices[1] == doctest::Approx(3.14159265 / 2));  // 90deg
  CHECK(top.steps.size() == 5);
  const model::Predicate& on = d.predicates[*d.findPredicate("On")];
  REQUIRE(on.sense);
  CHECK(d.nameOf(d.senses[on.sense->sense].name) == "resting_on");
  CHECK(on.sense->args == std::vector<std::uint32_t>{0, 1});
}

TEST_CASE("examples/blocks.btg checks clean and yields the expected model") {
  Checked c = checkRepoFile("examples/blocks.btg");
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  CHECK(d.nameOf(d.name) == "blocks");
  REQUIRE(c.result.files.size() == 2);  // the root first, then its import
  CHECK(c.sources.file(c.result.files[0].file).path().find("blocks.btg") != std::string::npos);
  CHECK(d.actions.size() == 3);
  CHECK(d.scenes.size() == 1);
  REQUIRE(d.task_sets.size() == 1);

  const model::ActionSchema& pick = d.actions[*d.findAction("Pick")];
  CHECK(d.toString(pick.pre.literals[2], pick) == "Clear(x)");
  CHECK(pick.add.literals.size() == 2);
  CHECK(pick.cost == 1.0);
  REQUIRE(pick.policies.size() == 1);
  CHECK(d.nameOf(d.policies[pick.policies[0]].name) == "top_grasp");
  CHECK(d.policyArguments(pick, d.policies[pick.policies[0]]) == std::vector<std::uint32_t>{0, 1});

  const model::Scene& scene = d.scenes[0];
  REQUIRE(scene.bodies.size() == 6);
  CHECK(scene.bodies[0].role == model::BodyRole::Robot);
  CHECK(scene.bodies[0].shape.kind == model::Shape::Kind::Urdf);
  CHECK(scene.bodies[0].shape.urdf_path.find("stdlib/robots/panda.urdf") != std::string::npos);
  const model::SceneBody& table = scene.bodies[1];
  CHECK(table.role == model::BodyRole::Fixture);
  CHECK(table.shape.size[2] == doctest::Approx(0.04));  // 4cm
  CHECK(table.pose.position[2] == doctest::Approx(-0.02));
  CHECK(table.color[0] == doctest::Approx(0.55f));
  const model::SceneBody& a = scene.bodies[2];
  CHECK(a.mass == doctest::Approx(0.1));
  CHECK(a.shape.size[0] == doctest::Approx(0.04));

  const model::TaskSet& set = d.task_sets[0];
  CHECK(set.objects.size() == 6);  // the scene's bodies, in order
  CHECK(d.nameOf(set.objects[2].name) == "a");
  CHECK(set.objects[2].scene_body == 2);
  CHECK(set.init.size() == 9);
  REQUIRE(set.tasks.size() == 3);
  CHECK(d.toString(set.tasks[2].goal[2], set) == "On(b, d)");
  CHECK(d.objectsOfType(set, *d.findType("block")).size() == 4);
}

TEST_CASE("examples/cover.btg checks clean") {
  Checked c = checkRepoFile("examples/cover.btg");
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
  REQUIRE(c.hasModel());
  const model::Domain& d = c.domain();
  CHECK(d.task_sets[0].objects.size() == 8);
  const model::SceneBody& place_a = d.scenes[0].bodies[2];
  CHECK(place_a.shape.kind == model::Shape::Kind::Region);
  CHECK(place_a.shape.size[0] == doctest::Approx(0.08));
  CHECK(d.task_sets[0].tasks[1].goal.size() == 2);
}

TEST_CASE("the model dump of an example is stable and shows SI values") {
  Checked c = checkRepoFile("examples/blocks.btg");
  REQUIRE(c.hasModel());
  std::string text = model::dump(c.domain());
  CHECK(text == model::dump(checkRepoFile("examples/blocks.btg").domain()));
  CHECK(text.find("  object a: block = box(0.04, 0.04, 0.04) at (0.45, -0.15, 0.02)") !=
        std::string::npos);
  CHECK(text.find("urdf(\"robots/panda.urdf\")") != std::string::npos);
  CHECK(text.find(BTGC_SOURCE_ROOT) == std::string::npos);  // no machine-specific paths
}

TEST_CASE("declarations of every file are visible everywhere, in any order") {
  Files f;
  f.prelude = false;
  f.files["main.btg"] = R"(
import "lib.btg";
action Take(x: thing) { pre: Here(x); del: Here(x); }
)";
  f.files["lib.btg"] = "predicate Here(x: thing);\ntype thing;\n";
  Checked c = checkFiles(f);
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
  REQUIRE(c.hasModel());
  CHECK(c.domain().findType("thing"));
  CHECK(c.result.files.size() == 2);
}

TEST_CASE("a name declared twice is E030 with a note at the first declaration") {
  Files f;
  f.prelude = false;
  f.files["main.btg"] = "import \"lib.btg\";\ntype thing;\n";
  f.files["lib.btg"] = "type other;\npredicate thing(x: other);\n";
  Checked c = checkFiles(f);
  REQUIRE(c.codes() == std::vector<std::string>{"E030"});
  const Diagnostic& d = *c.first("E030");
  CHECK(d.message == "type 'thing' is already declared");  // lib.btg is declared first
  REQUIRE(d.notes.size() == 1);
  CHECK(d.notes[0].message == "previously declared here");
  CHECK(c.sources.file(d.notes[0].span.file).path().find("lib.btg") != std::string::npos);
  CHECK_FALSE(c.hasModel());                 // errors: no model
  CHECK(c.result.files.size() == 2);            // but every AST
}

TEST_CASE("built-in names cannot be redeclared") {
  Checked c = checkText("type object;\ntype length;\n");
  CHECK(c.count("E030") == 2);
  CHECK(c.first("E030")->hint.find("built in") != std::string::npos);
}

TEST_CASE("one unknown predicate used five times in one action is one error") {
  Checked c = checkText(R"(
action A(r: arm, x: block, s: surface) {
  pre: Hodling(r, x), On(x, s), Hodling(r, x);
  add: Hodling(r, x), Hodling(x, r);
  del: Hodling(r, x, s);
}
action B(r: arm, x: block) { pre: Hodling(r, x); }
)");
  INFO(c.dump());
  // One E032 per action (not per use), no arity or type errors from the unknown predicate.
  REQUIRE(c.codes() == std::vector<std::string>{"E032", "E032"});
  const Diagnostic& d = *c.first("E032");
  CHECK(d.message == "unknown predicate 'Hodling'");
  CHECK(d.hint == "did you mean 'Holding'?");
  CHECK(d.notes.size() == 4);
  CHECK(d.fixes.size() == 5);  // one edit fixes every use
  CHECK(d.fixes[0].replacement == "Holding");
}

TEST_CASE("an unknown type makes dependent checks silent") {
  Checked c = checkText(R"(
type cube : movabel;
action A(r: arm, x: cube, s: surface) { pre: On(x, s), Holding(r, x); add: Clear(x); }
action B(r: arm, x: blok) { pre: Holding(r, x); }
)");
  INFO(c.dump());
  CHECK(c.codes() == std::vector<std::string>{"E031", "E031"});
  CHECK(c.first("E031")->hint == "did you mean 'movable'?");
  CHECK(c.first("E031")->fixes.at(0).replacement == "movable");
}

TEST_CASE("every diagnostic points into a real file") {
  Checked c = checkText(R"(
action A(r: arm, x: nope) { pre: Nope(r, x, y); add: ?; policy: nope; cost: 0; }
scene s { object o: nope = blob(1) at (1, 2) mass 0kg colour red; }
tasks T in nowhere { init: Nope(o); task t: goal On(o, o); }
)");
  CHECK(c.diagnostics.errorCount() >= 8);
  for (const Diagnostic& d : c.diagnostics.diagnostics()) {
    CHECK(d.span.valid());
    CHECK(d.span.file < c.sources.size());
    CHECK(d.span.end <= c.sources.file(d.span.file).text().size());
  }
}

TEST_CASE("mutated sources never crash the checker and every diagnostic has a location") {
  std::ifstream in(std::string(BTGC_SOURCE_ROOT) + "/examples/blocks.btg");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string original = buffer.str();
  const char* const fragments[] = {"x", "_", "?", "not ", "(", ")", ",", ";", "1cm", "-", "."};
  std::mt19937 random(20260101);  // fixed seed: the same mutations on every run
  for (int round = 0; round < 150; ++round) {
    std::string text = original;
    for (int edit = 0; edit < 3; ++edit) {
      std::size_t at = random() % text.size();
      std::size_t length = random() % 12;
      switch (random() % 3) {
        case 0: text.erase(at, length); break;
        case 1: text.insert(at, fragments[random() % std::size(fragments)]); break;
        case 2: text.insert(at, text.substr(random() % text.size(), length)); break;
      }
    }
    Files f;
    f.prelude = false;
    f.files["main.btg"] = text;
    Checked c = checkFiles(f);
    if (c.hasModel()) c.lint();
    for (const Diagnostic& d : c.diagnostics.diagnostics()) {
      REQUIRE(d.span.valid());
      REQUIRE(d.span.file < c.sources.size());
      REQUIRE(d.span.begin <= d.span.end);
      REQUIRE(d.span.end <= c.sources.file(d.span.file).text().size());
    }
  }
}
