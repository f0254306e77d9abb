#include "compiler/check/quantity.h"

#include <cmath>

#include "compiler/base/edit_distance.h"

namespace btgc::check {

using model::ValueKind;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr Unit kUnits[] = {
    {"m", ValueKind::Length, 1.0},     {"cm", ValueKind::Length, 0.01},
    {"mm", ValueKind::Length, 0.001},  {"deg", ValueKind::Angle, kPi / 180.0},
    {"rad", ValueKind::Angle, 1.0},    {"kg", ValueKind::Mass, 1.0},
    {"g", ValueKind::Mass, 0.001},     {"s", ValueKind::Duration, 1.0},
    {"ms", ValueKind::Duration, 0.001},
};
}  // namespace

const Unit* findUnit(std::string_view name) {
  for (const Unit& u : kUnits)
    if (name == u.name) return &u;
  return nullptr;
}

void reportUnknownUnit(CheckContext& ctx, const ast::NumberExpr& number) {
  std::vector<std::string> names;
  for (const Unit& u : kUnits) names.push_back(u.name);
  Span unit_span{number.span.file,
                 number.span.end - static_cast<std::uint32_t>(number.unit.size()), number.span.end};
  Diagnostic& d = ctx.diags.report(DiagnosticKind::UnknownUnit, unit_span, {number.unit});
  if (auto s = closestName(number.unit, names)) addDidYouMean(d, *s, {unit_span});
  else d.hint = "units are m cm mm (length), deg rad (angle), kg g (mass), s ms (duration)";
}

std::string describeExpr(const ast::Expr& expr) {
  struct Describe {
    std::string operator()(const ast::NumberExpr& n) const {
      if (n.unit.empty()) return "a number";
      const Unit* u = findUnit(n.unit);
      return u ? withArticle(u->kind) : "a number";
    }
    std::string operator()(const ast::NameExpr&) const { return "a name"; }
    std::string operator()(const ast::KeypointExpr&) const { return "a keypoint"; }
    std::string operator()(const ast::CallExpr&) const { return "a call"; }
    std::string operator()(const ast::TupleExpr& t) const {
      return "a tuple of " + std::to_string(t.elements.size()) + " element(s)";
    }
    std::string operator()(const ast::StringExpr&) const { return "a string"; }
    std::string operator()(const ast::NegateExpr& n) const {
      return n.operand ? describeExpr(*n.operand) : "a number";
    }
  };
  return std::visit(Describe{}, expr.node);
}

std::optional<double> constantQuantity(CheckContext& ctx, const ast::Expr& expr,
                                       ValueKind expected, BareNumbers bare) {
  if (const auto* neg = std::get_if<ast::NegateExpr>(&expr.node)) {
    if (neg->operand && std::holds_alternative<ast::NumberExpr>(neg->operand->node)) {
      auto v = constantQuantity(ctx, *neg->operand, expected, bare);
      if (v) return -*v;
      return std::nullopt;
    }
  }
  const auto* number = std::get_if<ast::NumberExpr>(&expr.node);
  if (!number) {
    ctx.diags.report(DiagnosticKind::UnitMismatch, expr.span(),
                     {withArticle(expected), describeExpr(expr)})
        .hint = "write a constant such as " +
                model::formatQuantity(expected == ValueKind::Angle ? 1.5 : 0.1, expected);
    return std::nullopt;
  }
  if (number->unit.empty()) {
    if (bare == BareNumbers::Warn) ctx.recordBareNumber(number->value, expected, number->span);
    return number->value;
  }
  const Unit* unit = findUnit(number->unit);
  if (!unit) {
    reportUnknownUnit(ctx, *number);
    return std::nullopt;
  }
  if (unit->kind != expected) {
    ctx.diags.report(DiagnosticKind::UnitMismatch, number->span,
                     {withArticle(expected), withArticle(unit->kind)});
    return std::nullopt;
  }
  return number->value * unit->to_si;
}

std::optional<model::Vec3> constantPoint(CheckContext& ctx, const ast::Expr& expr,
                                         const char* what) {
  const auto* tuple = std::get_if<ast::TupleExpr>(&expr.node);
  if (!tuple || tuple->elements.size() != 3) {
    ctx.diags.report(DiagnosticKind::UnitMismatch, expr.span(),
                     {std::string(what) + " (x, y, z)", describeExpr(expr)})
        .hint = "write three lengths, e.g. (0.5, 0, 4cm); bare numbers are metres";
    return std::nullopt;
  }
  model::Vec3 out{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!tuple->elements[i]) return std::nullopt;  // the parser reported it
    auto v = constantQuantity(ctx, *tuple->elements[i], ValueKind::Length, BareNumbers::Silent);
    if (v) out[i] = *v;
    else ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace btgc::check
