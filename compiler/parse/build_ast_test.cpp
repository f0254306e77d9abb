#include <doctest/doctest.h>

#include "compiler/parse/parse_test_util.h"

using namespace btgc;
using btgc::parse::testing::Parsed;

namespace {
template <typename T>
std::vector<const T*> declsOf(const ast::File& f) {
  std::vector<const T*> out;
  for (const ast::TopLevel& top : f.decls)
    if (auto* d = std::get_if<T>(&top.decl)) out.push_back(d);
  return out;
}
const ast::Expr& only(const ast::ExprPtr& e) { REQUIRE(e); return *e; }
}  // namespace

TEST_CASE("std/manipulation.btg: types, senses, primitives, predicates, policies") {
  Parsed p = Parsed::file("stdlib/std/manipulation.btg");
  CHECK(p.messages() == "");
  auto types = declsOf<ast::TypeDecl>(p.ast);
  REQUIRE(types.size() == 6);
  CHECK(types[2]->names[0].text == "surface");
  CHECK(types[2]->keypoints.size() == 2);
  CHECK(types[4]->parent->text == "surface");
  CHECK(types[4]->keypoints[0].text == "grasp");
  CHECK(declsOf<ast::SenseDecl>(p.ast).size() == 5);
  auto primitives = declsOf<ast::PrimitiveDecl>(p.ast);
  REQUIRE(primitives.size() == 9);
  CHECK(primitives[6]->name.text == "require_empty");
  CHECK(primitives[7]->name.text == "above");
  CHECK(primitives[7]->result->text == "point");
  CHECK(!primitives[0]->result);
  auto predicates = declsOf<ast::PredicateDecl>(p.ast);
  REQUIRE(predicates.size() == 5);
  CHECK(predicates[0]->sense->sense.text == "resting_on");
  CHECK(predicates[0]->sense->args.size() == 2);

  auto policies = declsOf<ast::PolicyDecl>(p.ast);
  REQUIRE(policies.size() == 2);
  const ast::PolicyDecl& top = *policies[0];
  CHECK(top.name.text == "top_grasp");
  REQUIRE(top.hyperparams.size() == 2);
  CHECK(top.hyperparams[0].kind.text == "length");
  const auto& lo = std::get<ast::NumberExpr>(only(top.hyperparams[0].range->first).node);
  CHECK(lo.value == 4);
  CHECK(lo.unit == "cm");
  CHECK(std::get<ast::NumberExpr>(only(top.hyperparams[0].default_value).node).value == 10);
  CHECK(top.hyperparams[1].choices.size() == 2);
  CHECK(!top.hyperparams[1].range);
  REQUIRE(top.steps.size() == 5);
  const ast::CallExpr& reach = top.steps[1];
  CHECK(reach.callee.text == "reach");
  REQUIRE(reach.args.size() == 3);
  const auto& above = std::get<ast::CallExpr>(only(reach.args[1]).node);
  CHECK(above.callee.text == "above");
  const auto& grasp = std::get<ast::KeypointExpr>(only(above.args[0]).node);
  CHECK(grasp.object.text == "x");
  CHECK(grasp.keypoint.text == "grasp");
  CHECK(p.where(grasp.span) == "49:18");
  CHECK(p.where(reach.span) == "49:3");
  CHECK(p.where(reach.args[2]->span()) == "49:38");
}

TEST_CASE("examples/blocks.btg: actions, scene and task set") {
  Parsed p = Parsed::file("examples/blocks.btg");
  CHECK(p.messages() == "");
  CHECK(p.ast.domain->text == "blocks");
  REQUIRE(p.ast.imports.size() == 1);
  CHECK(p.ast.imports[0].path == "std/manipulation.btg");
  auto actions = declsOf<ast::ActionDecl>(p.ast);
  REQUIRE(actions.size() == 3);
  const ast::ActionDecl& pick = *actions[0];
  CHECK(pick.name.text == "Pick");
  CHECK(pick.params.size() == 3);
  CHECK(pick.params[2].type.text == "surface");
  REQUIRE(pick.pre);
  CHECK(pick.pre->literals.size() == 3);
  CHECK(pick.pre->literals[1].predicate.text == "On");
  CHECK(pick.pre->literals[1].args[1].name.text == "s");
  CHECK(p.where(pick.pre->span) == "8:3");
  CHECK(p.where(pick.pre->literals[1].span) == "8:22");
  CHECK(pick.policies.size() == 1);
  CHECK(pick.policies[0].text == "top_grasp");
  CHECK(p.ast.decls[0].doc->text == "Pick a clear block up from whatever it rests on.");

  auto scenes = declsOf<ast::SceneDecl>(p.ast);
  REQUIRE(scenes.size() == 1);
  REQUIRE(scenes[0]->items.size() == 6);
  const ast::SceneItem& panda = scenes[0]->items[0];
  CHECK(panda.kind == ast::SceneItemKind::Robot);
  CHECK(panda.shape.callee.text == "urdf");
  CHECK(std::get<ast::StringExpr>(only(panda.shape.args[0]).node).value == "robots/panda.urdf");
  CHECK(std::get<ast::TupleExpr>(only(panda.position).node).elements.size() == 3);
  const ast::SceneItem& a = scenes[0]->items[2];
  CHECK(a.kind == ast::SceneItemKind::Object);
  REQUIRE(a.properties.size() == 2);
  CHECK(a.properties[0].key.text == "mass");
  CHECK(std::get<ast::NumberExpr>(only(a.properties[0].value).node).unit == "kg");
  CHECK(std::get<ast::NameExpr>(only(a.properties[1].value).node).name.text == "red");
  const auto& at = std::get<ast::TupleExpr>(only(a.position).node);
  const auto& minus = std::get<ast::NegateExpr>(only(at.elements[1]).node);
  CHECK(std::get<ast::NumberExpr>(only(minus.operand).node).value == doctest::Approx(0.15));

  auto tasks = declsOf<ast::TaskSetDecl>(p.ast);
  REQUIRE(tasks.size() == 1);
  CHECK(tasks[0]->scene->text == "table_top");
  CHECK(tasks[0]->init.size() == 9);
  REQUIRE(tasks[0]->tasks.size() == 3);
  CHECK(tasks[0]->tasks[2].name.text == "hard");
  CHECK(tasks[0]->tasks[2].goal.size() == 3);
  CHECK(p.where(tasks[0]->tasks[2].goal[0].span) == "44:21");
}

TEST_CASE("examples/cover.btg parses into two actions, a scene and a task set") {
  Parsed p = Parsed::file("examples/cover.btg");
  CHECK(p.messages() == "");
  CHECK(declsOf<ast::ActionDecl>(p.ast).size() == 2);
  CHECK(declsOf<ast::SceneDecl>(p.ast)[0]->items.size() == 8);
  CHECK(declsOf<ast::TaskSetDecl>(p.ast)[0]->tasks.size() == 3);
}

TEST_CASE("holes, empty lists, negation, wildcards and cost") {
  Parsed p = Parsed::text(
      "action A(r: arm, x: block) {\n"
      "  pre: ?;\n"
      "  add: ;\n"
      "  del: On(x, _), not Clear(x);\n"
      "  policy: a | b;\n"
      "  cost: 2.5;\n"
      "}\n");
  CHECK(p.messages() == "");
  const auto& a = *declsOf<ast::ActionDecl>(p.ast)[0];
  CHECK(a.pre->hole);
  CHECK(a.pre->literals.empty());
  CHECK(!a.add->hole);
  CHECK(a.add->literals.empty());
  CHECK(a.del->literals[0].args[1].wildcard);
  CHECK(a.del->literals[0].args[1].name.text == "_");
  CHECK(a.del->literals[1].negated);
  CHECK(a.policies.size() == 2);
  CHECK(*a.cost == 2.5);
  CHECK(p.where(a.cost_span) == "6:3");
}

TEST_CASE("a clause given twice is reported and the first one kept") {
  Parsed p = Parsed::text("action A(r: arm) {\n  pre: X(r);\n  pre: Y(r);\n  cost: 1;\n  cost: 2;\n}\n");
  CHECK(p.messages() ==
        "3:3: E048 'pre' appears more than once in action 'A'\n"
        "5:3: E048 'cost' appears more than once in action 'A'\n");
  REQUIRE(p.diagnostics.diagnostics()[0].notes.size() == 1);
  CHECK(p.where(p.diagnostics.diagnostics()[0].notes[0].span) == "2:3");
  const auto& a = *declsOf<ast::ActionDecl>(p.ast)[0];
  CHECK(a.pre->literals[0].predicate.text == "X");
  CHECK(*a.cost == 1);
}

TEST_CASE("expressions: (e) is e, tuples, strings with escapes, names usable as soft keywords") {
  Parsed p = Parsed::text(
      "type robot, object;\n"
      "scene s {\n"
      "  object object: robot = box((4cm), 2, -(1)) at p keypoint handle = (0, 0.1, 0.2) label \"a\\\"b\\\\\";\n"
      "}\n");
  CHECK(p.messages() == "");
  const auto& item = declsOf<ast::SceneDecl>(p.ast)[0]->items[0];
  CHECK(item.name.text == "object");
  CHECK(item.type.text == "robot");
  CHECK(std::get<ast::NumberExpr>(only(item.shape.args[0]).node).unit == "cm");
  CHECK(std::holds_alternative<ast::NegateExpr>(only(item.shape.args[2]).node));
  CHECK(std::get<ast::NameExpr>(only(item.position).node).name.text == "p");
  REQUIRE(item.properties.size() == 2);
  CHECK(item.properties[0].key.text == "keypoint");
  CHECK(item.properties[0].sub_name->text == "handle");
  CHECK(std::get<ast::TupleExpr>(only(item.properties[0].value).node).elements.size() == 3);
  CHECK(std::get<ast::StringExpr>(only(item.properties[1].value).node).value == "a\"b\\");
}

TEST_CASE("errors the grammar cannot express") {
  Parsed escape = Parsed::text("import \"a\\nb\";\n");
  CHECK(escape.messages() == "1:10: E013 unknown escape sequence '\\n' in a string\n");
  CHECK(escape.ast.imports[0].path == "a\\nb");  // kept as written
  Parsed big = Parsed::text("policy p() { param a: length = 1e999m; }\n");
  CHECK(big.messages() == "1:32: E013 number '1e999m' is out of range\n");
  Parsed domains = Parsed::text("domain a;\ndomain b;\n");
  CHECK(domains.messages() == "2:8: E013 a file declares its domain once; it is already 'a'\n");
  CHECK(domains.ast.domain->text == "a");
}

TEST_CASE("task sets: objects, several init clauses, scene optional") {
  Parsed p = Parsed::text("tasks T {\n  objects x, y: block;\n  init: A(x);\n  init: B(y);\n  task t: goal A(y);\n}\n");
  CHECK(p.messages() == "");
  const auto& t = *declsOf<ast::TaskSetDecl>(p.ast)[0];
  CHECK(!t.scene);
  REQUIRE(t.objects.size() == 1);
  CHECK(t.objects[0].names.size() == 2);
  CHECK(t.objects[0].type.text == "block");
  CHECK(t.init.size() == 2);
  CHECK(p.where(t.init_span) == "3:3");
}

TEST_CASE("the AST dump is one node per line with line:col spans") {
  Parsed p = Parsed::text("// A block.\ntype block : movable;\naction A(r: arm) {\n  pre: X(r);\n  policy: p;\n}\n");
  CHECK(p.dump() ==
        "file test.btg\n"
        "  type block : movable  2:1-22\n"
        "    doc \"A block.\"  1:1-12\n"
        "  action A  3:1-6:2\n"
        "    param r: arm  3:10-16\n"
        "    pre  4:3-13\n"
        "      X(r)  4:8-12\n"
        "    policy p\n");
}
