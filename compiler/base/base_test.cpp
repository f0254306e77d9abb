#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "compiler/base/edit_distance.h"
#include "compiler/base/source.h"
#include "compiler/base/symbol.h"

using namespace btgc;

TEST_CASE("line and column are 1-based and clamped to the file") {
  SourceFile f("a.btg", "ab\ncd\n");
  CHECK(f.lineCol(0).line == 1);
  CHECK(f.lineCol(4).line == 2);
  CHECK(f.lineCol(4).column == 2);
  CHECK(f.lineCol(1000).line == 3);  // past the end: the last position, never beyond
  CHECK(f.lineCol(1000).column == 1);
  CHECK(f.line(2) == "cd");
  CHECK(f.line(99).empty());
  CHECK(f.offsetOf({2, 99}) == 5);
}

TEST_CASE("interning gives equal symbols for equal names") {
  SymbolTable t;
  Symbol a = t.intern("On");
  CHECK(t.intern("On") == a);
  CHECK(t.intern("Holding") != a);
  CHECK(t.name(a) == "On");
  CHECK_FALSE(t.find("Clear").valid());
}

TEST_CASE("closest name suggests plausible typos only") {
  std::vector<std::string> names{"Holding", "HandEmpty", "On"};
  CHECK(closestName("Holdng", names) == "Holding");
  CHECK(closestName("handempty", names) == "HandEmpty");
  CHECK_FALSE(closestName("Teleport", names).has_value());
}
