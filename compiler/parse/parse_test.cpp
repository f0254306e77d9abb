#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>

#include "compiler/parse/parse.h"
#include "compiler/parse/parse_test_util.h"

using namespace btgc;
using btgc::parse::testing::Parsed;

TEST_CASE("the stdlib and the examples parse without diagnostics") {
  for (const char* path : {"stdlib/std/manipulation.btg", "examples/blocks.btg", "examples/cover.btg"}) {
    CAPTURE(path);
    Parsed p = Parsed::file(path);
    CHECK(p.messages() == "");
    CHECK(!p.ast.decls.empty());
  }
}
