#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "compiler/fmt/fmt.h"

namespace btgc::fmt {
namespace {

std::string format(const std::string& text, FormatOptions options = {}) {
  std::optional<std::string> formatted = Format(text, options);
  REQUIRE(formatted.has_value());
  CHECK(Format(*formatted, options) == *formatted);  // idempotent, whatever the test
  return *formatted;
}

TEST_CASE("spacing and indentation are canonical") {
  CHECK(format("domain   d ;import \"std/manipulation.btg\" ;") ==
        "domain d;\nimport \"std/manipulation.btg\";\n");
  CHECK(format("type block:movable keypoints( grasp ,top );") ==
        "type block : movable keypoints(grasp, top);\n");
  CHECK(format("action Pick(r:arm,x:block){pre:HandEmpty(r);add:Holding(r,x);del:HandEmpty(r);"
               "policy:top_grasp|side_grasp;cost:2;}") ==
        "action Pick(r: arm, x: block) {\n"
        "  pre: HandEmpty(r);\n"
        "  add: Holding(r, x);\n"
        "  del: HandEmpty(r);\n"
        "  policy: top_grasp | side_grasp;\n"
        "  cost: 2;\n"
        "}\n");
  CHECK(format("action A(r: arm) { pre: ?; del: ; add: not   On(r, _); }") ==
        "action A(r: arm) {\n  pre: ?;\n  del: ;\n  add: not On(r, _);\n}\n");
}

TEST_CASE("policies, scenes and tasks") {
  CHECK(format("policy p(r: arm, x: movable) { param a: length in [ 4cm , 20cm ]=10cm; "
               "param y: angle in { 0deg , 90deg }; reach(r, above(x . grasp, a), y); }") ==
        "policy p(r: arm, x: movable) {\n"
        "  param a: length in [4cm, 20cm] = 10cm;\n"
        "  param y: angle in {0deg, 90deg};\n"
        "  reach(r, above(x.grasp, a), y);\n"
        "}\n");
  CHECK(format("scene s { object a: block = box(4cm,4cm,4cm) at(0.4, - 0.1, 0) color(1, 0, 0) "
               "keypoint top = (0, 0, 0.02); }") ==
        "scene s {\n"
        "  object a: block = box(4cm, 4cm, 4cm) at (0.4, -0.1, 0) color (1, 0, 0) "
        "keypoint top = (0, 0, 0.02);\n"
        "}\n");
  CHECK(format("tasks T in s { objects x, y: block; init: On(a, t);\n"
               "task easy: goal On(a, b); task medium: goal On(c, b), On(b, a); }") ==
        "tasks T in s {\n"
        "  objects x, y: block;\n"
        "  init: On(a, t);\n"
        "  task easy:   goal On(a, b);\n"
        "  task medium: goal On(c, b), On(b, a);\n"
        "}\n");
}

TEST_CASE("consecutive predicates align their sense bindings, and a blank line ends the run") {
  CHECK(format("predicate On(x: movable, s: surface) sense resting_on(x, s);\n"
               "predicate Clear(s: surface) sense nothing_on(s);\n"
               "\n\n\n"
               "predicate HandEmpty(r: arm) sense gripper_empty(r);\n") ==
        "predicate On(x: movable, s: surface) sense resting_on(x, s);\n"
        "predicate Clear(s: surface)          sense nothing_on(s);\n"
        "\n"
        "predicate HandEmpty(r: arm) sense gripper_empty(r);\n");
}

TEST_CASE("literal lists keep the author's line breaks and wrap long lines under the first literal") {
  CHECK(format("tasks T { init: A(a), B(b),\n C(c); }") ==
        "tasks T {\n  init: A(a), B(b),\n        C(c);\n}\n");
  FormatOptions narrow;
  narrow.max_width = 32;
  CHECK(format("action A(r: arm) { pre: Holding(r, x), Clear(x), On(x, y), Clear(y); }", narrow) ==
        "action A(r: arm) {\n"
        "  pre: Holding(r, x), Clear(x),\n"
        "       On(x, y), Clear(y);\n"
        "}\n");
}

TEST_CASE("comments are kept where they are") {
  const std::string text =
      "// header\n"
      "\n"
      "domain d;   // trailing\n"
      "/* block\n   comment */\n"
      "action A(r: arm) { // after the brace\n"
      "  // inside\n"
      "  pre: A(r), // first group\n"
      "  B(r);\n"
      "  add: C(/* inline */ r);\n"
      "  // before the brace\n"
      "}\n"
      "// the end\n";
  CHECK(format(text) ==
        "// header\n"
        "\n"
        "domain d;  // trailing\n"
        "/* block\n   comment */\n"
        "action A(r: arm) {  // after the brace\n"
        "  // inside\n"
        "  pre: A(r),  // first group\n"
        "       B(r);\n"
        "  add: C( /* inline */ r);\n"
        "  // before the brace\n"
        "}\n"
        "// the end\n");
}

TEST_CASE("trailing comments of consecutive lines are aligned") {
  CHECK(format("primitive a(r: arm); // one\nprimitive bbbb(r: arm);   // two\n") ==
        "primitive a(r: arm);     // one\nprimitive bbbb(r: arm);  // two\n");
}

TEST_CASE("blank lines: at most one, none after an opening or before a closing brace") {
  CHECK(format("domain d;\n\n\n\ntype a;\ntype b;\nscene s {\n\n  robot r: arm = urdf(\"x\");\n\n}\n") ==
        "domain d;\n\ntype a;\ntype b;\nscene s {\n  robot r: arm = urdf(\"x\");\n}\n");
  CHECK(format("") == "");
  CHECK(format("// only a comment") == "// only a comment\n");
}

TEST_CASE("a file with syntax or lexical errors is not formatted") {
  CHECK_FALSE(Format("action A( {").has_value());
  CHECK_FALSE(Format("type a; $").has_value());
  CHECK_FALSE(Format("/* unterminated").has_value());
}

TEST_CASE("formatting edits touch only the whitespace between tokens") {
  const std::string original = "domain   d;\ntype a ;\n";
  const std::string formatted = *Format(original);
  std::vector<TextEdit> edits = FormattingEdits(original, formatted);
  REQUIRE(edits.size() == 2);
  CHECK(edits[0].begin == 6);
  CHECK(edits[0].end == 9);
  CHECK(edits[0].replacement == " ");
  CHECK(original.substr(edits[1].begin, edits[1].end - edits[1].begin) == " ");
  CHECK(edits[1].replacement.empty());
  std::string applied = original;
  for (auto it = edits.rbegin(); it != edits.rend(); ++it)
    applied.replace(it->begin, it->end - it->begin, it->replacement);
  CHECK(applied == formatted);
  CHECK(FormattingEdits(formatted, formatted).empty());
}

TEST_CASE("unified diff") {
  CHECK(UnifiedDiff("a\nb\n", "a\nb\n", "f.btg").empty());
  CHECK(UnifiedDiff("a\nb\nc\n", "a\nB\nc\n", "f.btg") ==
        "--- a/f.btg\n+++ b/f.btg\n@@ -1,3 +1,3 @@\n a\n-b\n+B\n c\n");
}

}  // namespace
}  // namespace btgc::fmt
