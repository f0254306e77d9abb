// Internal to compiler/check: units and constant quantities (`4cm`, `-0.1`, `90deg`), which the
// policy, hyperparameter and scene checks share. Values are converted to SI (m, rad, kg, s).
#pragma once

#include <optional>
#include <string_view>

#include "compiler/check/check_context.h"

namespace btgc::check {

struct Unit {
  const char* name;
  model::ValueKind kind;
  double to_si;
};
const Unit* findUnit(std::string_view name);  // nullptr when unknown

// How a number without a unit is read where a quantity is expected.
enum class BareNumbers {
  Warn,    // recorded for W010 (policy arguments, ranges, sizes, mass, yaw)
  Silent,  // positions and offsets: bare numbers are metres by definition
};

// The SI value of a quantity literal (a number, or a negated one) of kind `expected`.
// Reports E043 (unknown unit), E044 (wrong kind, or not a constant) and returns nullopt.
std::optional<double> constantQuantity(CheckContext& ctx, const ast::Expr& expr,
                                       model::ValueKind expected, BareNumbers bare);

// `(x, y, z)` of lengths: positions, keypoint offsets. E044 when it is not one.
std::optional<model::Vec3> constantPoint(CheckContext& ctx, const ast::Expr& expr,
                                         const char* what);

// "a name", "a call", "a tuple of 2 elements": what an expression is, for E044 messages.
std::string describeExpr(const ast::Expr& expr);

// Reports E043 for a number with an unknown unit, with "did you mean" on the unit's span.
void reportUnknownUnit(CheckContext& ctx, const ast::NumberExpr& number);

}  // namespace btgc::check
