#include "compiler/emit/btg_source.h"

#include <doctest/doctest.h>

#include "compiler/emit/test_domains.h"

namespace btgc::emit {
namespace {

TEST_CASE("an action prints as the declaration a user would write") {
  model::Domain d = testing::stackDomain();
  CHECK(ActionSource(d, d.actions[0]) ==
        "action Pick(r: arm, x: block, s: surface) {\n"
        "  pre: HandEmpty(r), On(x, s), Clear(x), not Broken(x);\n"
        "  add: Holding(r, x), Clear(s);\n"
        "  del: HandEmpty(r), On(x, s);\n"
        "}\n");
  // A cost other than 1, a wildcard delete, a hole, a comment.
  CHECK(ActionSource(d, d.actions[1]).find("  cost: 2;\n") != std::string::npos);
  CHECK(ActionSource(d, d.actions[2]).find("  del: Holding(r, x), On(x, _);\n") != std::string::npos);
  CHECK(ActionSource(d, d.actions[3], "grounded\nby btgc") ==
        "// grounded\n// by btgc\n"
        "action Push(x: block) {\n"
        "  pre: ?;\n"
        "  add: On(x, table);\n"
        "  del: ;\n"
        "}\n");
}

TEST_CASE("edits replace their spans and append the rest") {
  const std::string text = "one two three";
  Span two{0, 4, 7};
  Span three{0, 8, 13};
  CHECK(EditSource(text, {{three, "3"}, {two, "2"}}) == "one 2 3");
  CHECK(EditSource(text, {{Span{}, "four\n"}}) == "one two three\n\nfour\n");
  CHECK(EditSource(text, {}) == text);
}

}  // namespace
}  // namespace btgc::emit
