#include "compiler/check/scene_properties.h"

#include "compiler/base/edit_distance.h"
#include "compiler/check/quantity.h"

namespace btgc::check {

using model::ValueKind;
using Target = ScenePropertyRule::Target;

const std::vector<ScenePropertyRule>& scenePropertyRules() {
  static const std::vector<ScenePropertyRule> rules = {
      {"mass", Target::Mass, ValueKind::Mass},
      {"yaw", Target::Yaw, ValueKind::Angle},
      {"color", Target::Color, ValueKind::Scalar},
      {"keypoint", Target::Keypoint, ValueKind::Point},
  };
  return rules;
}

const ScenePropertyRule* findScenePropertyRule(const std::string& key) {
  for (const ScenePropertyRule& r : scenePropertyRules())
    if (key == r.key) return &r;
  return nullptr;
}

namespace {

struct NamedColor {
  const char* name;
  std::array<float, 3> rgb;
};
constexpr NamedColor kPalette[] = {
    {"red", {0.85f, 0.15f, 0.15f}},   {"green", {0.2f, 0.7f, 0.2f}},
    {"blue", {0.2f, 0.35f, 0.85f}},   {"yellow", {0.95f, 0.85f, 0.2f}},
    {"orange", {1.0f, 0.55f, 0.1f}},  {"purple", {0.55f, 0.25f, 0.7f}},
    {"white", {0.95f, 0.95f, 0.95f}}, {"black", {0.05f, 0.05f, 0.05f}},
    {"gray", {0.5f, 0.5f, 0.5f}},     {"brown", {0.5f, 0.3f, 0.15f}},
};
constexpr const char* kColorHint =
    "use red, green, blue, yellow, orange, purple, white, black, gray or brown, or (r, g, b) "
    "with each component in [0, 1]";

std::optional<std::array<float, 3>> color(CheckContext& ctx, const ast::Expr& value) {
  if (const auto* name = std::get_if<ast::NameExpr>(&value.node)) {
    std::vector<std::string> names;
    for (const NamedColor& c : kPalette) {
      if (name->name.text == c.name) return c.rgb;
      names.push_back(c.name);
    }
    Diagnostic& d = ctx.diags.report(DiagnosticKind::InvalidColor, name->name.span,
                                     {"'" + name->name.text + "'"});
    if (auto s = closestName(name->name.text, names)) addDidYouMean(d, *s, {name->name.span});
    else d.hint = kColorHint;
    return std::nullopt;
  }
  const auto* tuple = std::get_if<ast::TupleExpr>(&value.node);
  std::array<float, 3> rgb{};
  bool ok = tuple && tuple->elements.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const auto* n = tuple->elements[i] ? std::get_if<ast::NumberExpr>(&tuple->elements[i]->node)
                                       : nullptr;
    ok = n && n->unit.empty() && n->value >= 0 && n->value <= 1;
    if (ok) rgb[i] = static_cast<float>(n->value);
  }
  if (ok) return rgb;
  ctx.diags.report(DiagnosticKind::InvalidColor, value.span(), {ctx.text(value.span())}).hint =
      kColorHint;
  return std::nullopt;
}

}  // namespace

std::optional<Span> applySceneProperties(CheckContext& ctx,
                                         const std::vector<ast::SceneProperty>& properties,
                                         model::SceneBody& body) {
  std::optional<Span> mass_span;
  std::vector<const ast::SceneProperty*> seen;
  for (const ast::SceneProperty& p : properties) {
    const ScenePropertyRule* rule = findScenePropertyRule(p.key.text);
    if (!rule) {
      std::vector<std::string> keys;
      for (const ScenePropertyRule& r : scenePropertyRules()) keys.push_back(r.key);
      Diagnostic& d = ctx.diags.report(DiagnosticKind::UnknownSceneProperty, p.key.span, {p.key.text});
      if (auto s = closestName(p.key.text, keys)) addDidYouMean(d, *s, {p.key.span});
      else d.hint = "known properties: mass, yaw, color, keypoint NAME = (x, y, z)";
      continue;
    }
    // `keypoint a = ...` and `keypoint b = ...` are different properties.
    auto same = [&](const ast::SceneProperty* q) {
      return q->key.text == p.key.text &&
             (!p.sub_name || (q->sub_name && q->sub_name->text == p.sub_name->text));
    };
    bool repeated = false;
    for (const ast::SceneProperty* q : seen)
      if (same(q)) {
        const ast::Name& name = p.sub_name ? *p.sub_name : p.key;
        ctx.reportDuplicate(p.sub_name ? "keypoint" : "property", name,
                            q->sub_name ? q->sub_name->span : q->key.span);
        repeated = true;
        break;
      }
    seen.push_back(&p);
    if (repeated || !p.value) continue;
    switch (rule->target) {
      case Target::Mass:
        if (auto v = constantQuantity(ctx, *p.value, ValueKind::Mass, BareNumbers::Warn)) {
          body.mass = *v;
          mass_span = p.value->span();
        } else {
          mass_span = Span{};  // given but invalid: reported already
        }
        break;
      case Target::Yaw:
        if (auto v = constantQuantity(ctx, *p.value, ValueKind::Angle, BareNumbers::Warn))
          body.pose.yaw = *v;
        break;
      case Target::Color:
        if (auto rgb = color(ctx, *p.value)) body.color = *rgb;
        break;
      case Target::Keypoint:
        if (!p.sub_name) break;  // the grammar always names a keypoint
        if (auto offset = constantPoint(ctx, *p.value, "a keypoint offset"))
          body.keypoints.emplace_back(ctx.intern(p.sub_name->text), *offset);
        break;
      case Target::Extra: {
        model::BodyProperty extra;
        extra.key = ctx.intern(p.key.text);
        extra.kind = rule->kind;
        extra.span = p.span;
        if (rule->kind == ValueKind::String) {
          if (const auto* s = std::get_if<ast::StringExpr>(&p.value->node)) extra.text = s->value;
          else if (const auto* n = std::get_if<ast::NameExpr>(&p.value->node)) extra.text = n->name.text;
          else {
            ctx.diags.report(DiagnosticKind::UnitMismatch, p.value->span(),
                             {"a name or a string", describeExpr(*p.value)});
            break;
          }
        } else if (auto v = constantQuantity(ctx, *p.value, rule->kind, BareNumbers::Warn)) {
          extra.value = *v;
        } else {
          break;
        }
        body.properties.push_back(std::move(extra));
        break;
      }
    }
  }
  return mass_span;
}

}  // namespace btgc::check
