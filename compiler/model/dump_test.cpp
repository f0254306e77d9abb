#include <doctest/doctest.h>

#include "compiler/model/domain.h"
#include "compiler/model/test_domain.h"

using namespace btgc::model;

TEST_CASE("the dump shows resolved names and SI values, one declaration per line") {
  Domain d = testing::makeSmallDomain();
  std::string text = dump(d);
  CHECK(text.rfind("domain small\n", 0) == 0);
  CHECK(text.find("type object\n") != std::string::npos);
  CHECK(text.find("type block : movable\n") != std::string::npos);
  CHECK(text.find("type surface : object keypoints(top)\n") != std::string::npos);
  CHECK(text.find("predicate On(x: movable, s: surface)\n") != std::string::npos);
  CHECK(text.find("action Pick(x: block, s: surface) cost 1\n"
                  "  pre: On(x, s), not Clear(x)\n"
                  "  add: ?\n"
                  "  del: On(x, _), Clear(table)\n"
                  "  policy: grasp\n") != std::string::npos);
  CHECK(text.find("  param approach: length in [0.04m, 0.2m] = 0.1m\n") != std::string::npos);
  CHECK(text.find("tasks T\n  objects: table: surface, a: block, b: block\n"
                  "  init: On(a, table), Clear(b)\n  task stack: goal On(a, b)\n") !=
        std::string::npos);
}

TEST_CASE("the dump is deterministic") {
  CHECK(dump(testing::makeSmallDomain()) == dump(testing::makeSmallDomain()));
}
