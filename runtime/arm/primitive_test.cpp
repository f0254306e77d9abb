#include "runtime/arm/primitive.h"

#include <doctest/doctest.h>

namespace btgc::arm {
namespace {

TEST_CASE("the standard registry names the primitives of std/manipulation.btg and household.btg") {
  const PrimitiveRegistry& registry = standardPrimitives();
  for (const char* step : {"open", "close", "reach", "lift", "retreat", "wait", "require_empty",
                           "swing", "pull", "push", "press"})
    CHECK(registry.find(step)->make_step);
  for (const char* value : {"above", "place_point", "inside_point", "out_of"})
    CHECK(registry.find(value)->compute);
  CHECK(registry.find("no_such_primitive") == nullptr);
}

TEST_CASE("step factories check their arguments and say what they expected") {
  const PrimitiveRegistry& registry = standardPrimitives();
  std::string error;
  CHECK(registry.find("reach")->make_step(
      {Value::ofBody(0), Value::ofPoint({0.4, 0, 0.2}), Value::ofNumber(0)}, &error));
  CHECK_FALSE(registry.find("reach")->make_step({Value::ofBody(0), Value::ofNumber(0.2)}, &error));
  CHECK(error == "reach takes (object, point, number) but got (object, number)");
  CHECK_FALSE(registry.find("wait")->make_step({Value::ofText("soon")}, &error));
  CHECK(error == "wait takes (number) but got (text)");
}

}  // namespace
}  // namespace btgc::arm
