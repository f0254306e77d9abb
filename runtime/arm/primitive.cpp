#include "runtime/arm/primitive.h"

#include <utility>

#include "runtime/arm/base_primitives.h"
#include "runtime/arm/dual_arm_primitives.h"
#include "runtime/arm/fixture_primitives.h"
#include "runtime/arm/keypoints.h"
#include "runtime/arm/motion_primitives.h"

namespace btgc::arm {

const char* stepStatusName(StepStatus status) {
  switch (status) {
    case StepStatus::Running: return "RUNNING";
    case StepStatus::Success: return "SUCCESS";
    case StepStatus::Failure: return "FAILURE";
  }
  return "?";
}

const char* valueKindName(Value::Kind kind) {
  switch (kind) {
    case Value::Kind::Number: return "number";
    case Value::Kind::Point: return "point";
    case Value::Kind::Body: return "object";
    case Value::Kind::Text: return "text";
  }
  return "?";
}

Value Value::ofNumber(double v) {
  Value x;
  x.kind = Kind::Number;
  x.number = v;
  return x;
}
Value Value::ofPoint(const Eigen::Vector3d& p) {
  Value x;
  x.kind = Kind::Point;
  x.point = p;
  return x;
}
Value Value::ofBody(sim::BodyIndex b) {
  Value x;
  x.kind = Kind::Body;
  x.body = b;
  return x;
}
Value Value::ofText(std::string t) {
  Value x;
  x.kind = Kind::Text;
  x.text = std::move(t);
  return x;
}

StepStatus PrimitiveStep::finish(StepStatus status, std::string reason) {
  outcome_.status = status;
  outcome_.reason = std::move(reason);
  if (status == StepStatus::Success) outcome_.completed = 1;
  return status;
}

void PrimitiveRegistry::add(const std::string& name, PrimitiveDefinition definition) {
  definitions_[name] = std::move(definition);
}

const PrimitiveDefinition* PrimitiveRegistry::find(const std::string& name) const {
  auto it = definitions_.find(name);
  return it == definitions_.end() ? nullptr : &it->second;
}

std::vector<std::string> PrimitiveRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& entry : definitions_) out.push_back(entry.first);
  return out;
}

namespace {

// Checks that `args` has the kinds `expected`; otherwise a sentence in *error.
bool expect(const char* primitive, const std::vector<Value>& args,
            std::initializer_list<Value::Kind> expected, std::string* error) {
  bool ok = args.size() == expected.size();
  std::size_t i = 0;
  for (Value::Kind kind : expected) {
    if (ok && args[i].kind != kind) ok = false;
    ++i;
  }
  if (ok) return true;
  std::string want;
  for (Value::Kind kind : expected)
    want += std::string(want.empty() ? "" : ", ") + valueKindName(kind);
  std::string got;
  for (const Value& v : args) got += std::string(got.empty() ? "" : ", ") + valueKindName(v.kind);
  *error = std::string(primitive) + " takes (" + want + ") but got (" + got + ")";
  return false;
}

using K = Value::Kind;
using Args = std::vector<Value>;
using StepPointer = std::unique_ptr<PrimitiveStep>;

PrimitiveDefinition step(StepFactory factory) { return {std::move(factory), {}}; }
PrimitiveDefinition value(ValueHelper helper) { return {{}, std::move(helper)}; }

}  // namespace

void registerStandardPrimitives(PrimitiveRegistry& registry) {
  registry.add("open", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("open", a, {K::Body}, e)) return nullptr;
                 return makeOpen(a[0].body);
               }));
  registry.add("close", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("close", a, {K::Body}, e)) return nullptr;
                 return makeClose(a[0].body);
               }));
  registry.add("reach", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("reach", a, {K::Body, K::Point, K::Number}, e)) return nullptr;
                 return makeReach(a[0].body, a[1].point, a[2].number);
               }));
  registry.add("lift", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("lift", a, {K::Body, K::Number}, e)) return nullptr;
                 return makeLift(a[0].body, a[1].number);
               }));
  registry.add("retreat", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("retreat", a, {K::Body, K::Number}, e)) return nullptr;
                 return makeRetreat(a[0].body, a[1].number);
               }));
  registry.add("wait", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("wait", a, {K::Number}, e)) return nullptr;
                 return makeWait(a[0].number);
               }));
  registry.add("require_empty", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("require_empty", a, {K::Body}, e)) return nullptr;
                 return makeRequireEmpty(a[0].body);
               }));
  registry.add("above", value([](const Args& a, const EvaluationContext&,
                                 std::string* e) -> std::optional<Value> {
                 if (!expect("above", a, {K::Point, K::Number}, e)) return std::nullopt;
                 return Value::ofPoint(above(a[0].point, a[1].number));
               }));
  registry.add("place_point", value([](const Args& a, const EvaluationContext& c,
                                       std::string* e) -> std::optional<Value> {
                 if (!expect("place_point", a, {K::Body, K::Body}, e)) return std::nullopt;
                 const auto p = placePoint(c, a[0].body, a[1].body, e);
                 if (!p) return std::nullopt;
                 return Value::ofPoint(*p);
               }));

  // Articulated fixtures and switches (stdlib/std/household.btg).
  registry.add("swing", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("swing", a, {K::Body, K::Point, K::Point, K::Number}, e)) return nullptr;
                 return makeSwing(a[0].body, a[2].point, a[3].number);
               }));
  registry.add("pull", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("pull", a, {K::Body, K::Point, K::Number}, e)) return nullptr;
                 return makePull(a[0].body, a[2].number, true);
               }));
  registry.add("push", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("push", a, {K::Body, K::Point, K::Number}, e)) return nullptr;
                 return makePull(a[0].body, a[2].number, false);
               }));
  registry.add("press", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("press", a, {K::Body, K::Point}, e)) return nullptr;
                 return makePress(a[0].body, a[1].point);
               }));
  registry.add("tilt", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("tilt", a, {K::Body, K::Number}, e)) return nullptr;
                 return makeTilt(a[0].body, a[1].number);
               }));
  registry.add("inside_point", value([](const Args& a, const EvaluationContext& c,
                                        std::string* e) -> std::optional<Value> {
                 if (!expect("inside_point", a, {K::Body, K::Body}, e)) return std::nullopt;
                 const auto p = insidePoint(c, a[0].body, a[1].body, e);
                 if (!p) return std::nullopt;
                 return Value::ofPoint(*p);
               }));
  registry.add("out_of", value([](const Args& a, const EvaluationContext& c,
                                  std::string* e) -> std::optional<Value> {
                 if (!expect("out_of", a, {K::Body, K::Point, K::Number}, e)) return std::nullopt;
                 return Value::ofPoint(outOf(c, a[0].body, a[1].point, a[2].number));
               }));

  // A mobile base (stdlib/std/household.btg).
  registry.add("move_base", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("move_base", a, {K::Body, K::Point, K::Number}, e)) return nullptr;
                 return makeMoveBase(a[0].body, a[1].point, a[2].number);
               }));
  registry.add("navigate", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("navigate", a, {K::Body, K::Body}, e)) return nullptr;
                 return makeNavigate(a[0].body, a[1].body);
               }));

  // Two arms (stdlib/std/dual_arm.btg).
  registry.add("hand_over", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("hand_over", a, {K::Body, K::Body, K::Body}, e)) return nullptr;
                 return makeHandOver(a[0].body, a[1].body, a[2].body);
               }));
  registry.add("grip_end", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("grip_end", a, {K::Body, K::Body}, e)) return nullptr;
                 return makeGripEnd(a[0].body, a[1].body);
               }));
  registry.add("lift_together", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("lift_together", a, {K::Body, K::Body, K::Body, K::Number}, e))
                   return nullptr;
                 return makeLiftTogether(a[0].body, a[1].body, a[2].body, a[3].number);
               }));
  registry.add("place_together", step([](const Args& a, std::string* e) -> StepPointer {
                 if (!expect("place_together", a, {K::Body, K::Body, K::Body, K::Body}, e))
                   return nullptr;
                 return makePlaceTogether(a[0].body, a[1].body, a[2].body, a[3].body);
               }));
}

const PrimitiveRegistry& standardPrimitives() {
  static const PrimitiveRegistry registry = [] {
    PrimitiveRegistry r;
    registerStandardPrimitives(r);
    return r;
  }();
  return registry;
}

}  // namespace btgc::arm
