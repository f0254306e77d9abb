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

TEST_CASE("a transposition of two adjacent characters is one edit") {
  CHECK(editDistance("Hodling", "Holding") == 1);
  CHECK(editDistance("ab", "ba") == 1);
  CHECK(editDistance("ca", "abc") == 3);  // optimal string alignment: no substring edited twice
  CHECK(editDistance("kitten", "sitting") == 3);
  CHECK(editDistance("", "abc") == 3);
  // "Pikc" is two edits away by Levenshtein, more than a 4-letter name allows; one by OSA.
  std::vector<std::string> names{"Pick", "Place"};
  CHECK(closestName("Pikc", names) == "Pick");
}

TEST_CASE("the bounded distance is exact up to its limit") {
  const char* words[] = {"", "a", "ab", "ba", "abc", "acb", "Holding", "Hodling", "HandEmpty",
                         "handempty", "On", "Clear", "Cleared", "kitten", "sitting"};
  for (const char* x : words)
    for (const char* y : words) {
      std::size_t exact = editDistance(x, y);
      for (std::size_t limit = 0; limit <= 9; ++limit) {
        CAPTURE(x);
        CAPTURE(y);
        CAPTURE(limit);
        std::size_t bounded = editDistanceAtMost(x, y, limit);
        if (exact <= limit) CHECK(bounded == exact);
        else CHECK(bounded > limit);
      }
    }
}
