#include "compiler/check/policy_expr.h"

#include "compiler/check/quantity.h"

namespace btgc::check {

using model::PolicyExpr;
using model::ValueKind;
using Tag = PolicyExprChecker::Typed::Tag;

std::vector<std::string> PolicyExprChecker::parameterNames() const {
  std::vector<std::string> names;
  for (const ast::Param& p : decl_.params) names.push_back(p.name.text);
  for (const ast::HyperParamDecl& h : decl_.hyperparams) names.push_back(h.name.text);
  return names;
}

std::string PolicyExprChecker::typedName(const Typed& t) const {
  switch (t.tag) {
    case Tag::Object: return ctx_.typeName(t.object);
    case Tag::Value: return model::valueKindName(t.value);
    case Tag::BareNumber: return "number";
    case Tag::Error: break;
  }
  return "?";
}

PolicyExprChecker::Typed PolicyExprChecker::infer(const ast::Expr& e) {
  Typed t;
  t.expr.span = e.span();
  if (const auto* n = std::get_if<ast::NumberExpr>(&e.node)) {
    t.expr.kind = PolicyExpr::Kind::Quantity;
    t.expr.value = n->value;
    if (n->unit.empty()) {
      t.tag = Tag::BareNumber;
    } else if (const Unit* unit = findUnit(n->unit)) {
      t.tag = Tag::Value;
      t.value = t.expr.quantity = t.expr.result = unit->kind;
      t.expr.value = n->value * unit->to_si;
    } else {
      reportUnknownUnit(ctx_, *n);
    }
  } else if (const auto* neg = std::get_if<ast::NegateExpr>(&e.node)) {
    if (neg->operand && std::holds_alternative<ast::NumberExpr>(neg->operand->node)) {
      t = infer(*neg->operand);
      t.expr.value = -t.expr.value;
      t.expr.span = e.span();
    } else if (neg->operand) {
      ctx_.diags.report(DiagnosticKind::UnitMismatch, neg->operand->span(),
                        {"a number after '-'", describeExpr(*neg->operand)})
          .hint = "'-' negates number literals only";
    }
  } else if (const auto* name = std::get_if<ast::NameExpr>(&e.node)) {
    t = inferName(*name);
  } else if (const auto* k = std::get_if<ast::KeypointExpr>(&e.node)) {
    t = inferKeypoint(*k);
  } else if (const auto* call = std::get_if<ast::CallExpr>(&e.node)) {
    t = inferCall(*call, false);
  } else if (const auto* tuple = std::get_if<ast::TupleExpr>(&e.node)) {
    t = inferTuple(*tuple);
  } else if (const auto* s = std::get_if<ast::StringExpr>(&e.node)) {
    t.tag = Tag::Value;
    t.value = t.expr.result = ValueKind::String;
    t.expr.kind = PolicyExpr::Kind::String;
    t.expr.text = s->value;
  }
  return t;
}

PolicyExprChecker::Typed PolicyExprChecker::inferName(const ast::NameExpr& e) {
  Typed t;
  t.expr.span = e.name.span;
  for (std::size_t i = 0; i < decl_.params.size(); ++i)
    if (decl_.params[i].name.text == e.name.text) {
      t.tag = Tag::Object;
      t.object = policy_.params[i].type.object_type;
      t.expr.kind = PolicyExpr::Kind::ObjectParam;
      t.expr.index = static_cast<std::uint32_t>(i);
      return t;
    }
  for (std::size_t i = 0; i < decl_.hyperparams.size(); ++i)
    if (decl_.hyperparams[i].name.text == e.name.text) {
      if (broken_hyperparams_[i]) return t;
      t.tag = Tag::Value;
      t.value = t.expr.result = policy_.hyperparams[i].kind;
      t.expr.kind = PolicyExpr::Kind::HyperParam;
      t.expr.index = static_cast<std::uint32_t>(i);
      return t;
    }
  unknown_.add(DiagnosticKind::UnknownVariable, e.name, parameterNames(),
               {e.name.text, contextName()});
  return t;
}

PolicyExprChecker::Typed PolicyExprChecker::inferKeypoint(const ast::KeypointExpr& e) {
  Typed t;
  t.expr.span = e.span;
  for (std::size_t i = 0; i < decl_.params.size(); ++i)
    if (decl_.params[i].name.text == e.object.text) {
      t.tag = Tag::Value;
      t.value = t.expr.result = ValueKind::Point;
      t.expr.kind = PolicyExpr::Kind::Keypoint;
      t.expr.index = static_cast<std::uint32_t>(i);
      t.expr.keypoint = ctx_.intern(e.keypoint.text);  // whether the type has it: lint (W008)
      return t;
    }
  for (std::size_t i = 0; i < decl_.hyperparams.size(); ++i)
    if (decl_.hyperparams[i].name.text == e.object.text) {
      ctx_.diags.report(DiagnosticKind::TypeMismatch, e.object.span,
                        {e.object.text, model::valueKindName(policy_.hyperparams[i].kind),
                         "a keypoint access", "object"})
          .hint = "keypoints belong to object parameters (x.grasp)";
      return t;
    }
  unknown_.add(DiagnosticKind::UnknownVariable, e.object, parameterNames(),
               {e.object.text, contextName()});
  return t;
}

std::optional<std::vector<PolicyExpr>> PolicyExprChecker::arguments(const ast::CallExpr& call,
                                                                   model::PrimitiveId index) {
  const model::Primitive& primitive = ctx_.domain.primitives[index];
  if (call.args.size() != primitive.params.size()) {
    ctx_.diags.report(DiagnosticKind::ArityMismatch, call.span,
                      {"primitive", call.callee.text, std::to_string(primitive.params.size()),
                       std::to_string(call.args.size())})
        .notes.push_back({primitive.span, "declared here"});
    for (const ast::ExprPtr& a : call.args)
      if (a) infer(*a);  // still resolve names inside
    return std::nullopt;
  }
  std::vector<PolicyExpr> args;
  bool ok = true;
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (!call.args[i]) return std::nullopt;
    Typed a = argument(*call.args[i], primitive.params[i], "primitive '" + call.callee.text + "'");
    ok = ok && a.tag != Tag::Error;
    args.push_back(std::move(a.expr));
  }
  if (!ok) return std::nullopt;
  return args;
}

PolicyExprChecker::Typed PolicyExprChecker::argument(const ast::Expr& e,
                                                     const model::Parameter& param,
                                                     const std::string& callee) {
  Typed t = infer(e);
  if (t.tag == Tag::Error) return t;
  auto mismatch = [&] {
    ctx_.diags.report(DiagnosticKind::TypeMismatch, e.span(),
                      {ctx_.text(e.span()), typedName(t), callee, ctx_.paramTypeName(param.type)})
        .notes.push_back({param.span, "parameter declared here"});
    t.tag = Tag::Error;
  };
  if (param.type.is_object) {
    if (t.tag != Tag::Object || !ctx_.compatible(t.object, param.type.object_type)) mismatch();
    return t;
  }
  ValueKind wanted = param.type.value;
  bool literal = t.expr.kind == PolicyExpr::Kind::Quantity;
  switch (t.tag) {
    case Tag::Object: mismatch(); break;
    case Tag::Value:
      if (t.value == wanted) break;
      if (!literal) {
        mismatch();
        break;
      }
      ctx_.diags.report(DiagnosticKind::UnitMismatch, e.span(),
                        {withArticle(wanted), withArticle(t.value)});
      t.tag = Tag::Error;
      break;
    case Tag::BareNumber:
      if (wanted == ValueKind::Point || wanted == ValueKind::String) {
        ctx_.diags.report(DiagnosticKind::UnitMismatch, e.span(), {withArticle(wanted), "a number"});
        t.tag = Tag::Error;
        break;
      }
      ctx_.recordBareNumber(t.expr.value, wanted, e.span());
      t.tag = Tag::Value;
      t.value = t.expr.quantity = t.expr.result = wanted;
      break;
    case Tag::Error: break;
  }
  return t;
}

PolicyExprChecker::Typed PolicyExprChecker::inferCall(const ast::CallExpr& call, bool as_step) {
  Typed t;
  t.expr.span = call.span;
  auto index = ctx_.find(call.callee.text, DeclKind::Primitive);
  if (!index) {
    unknown_.add(DiagnosticKind::UnknownPrimitive, call.callee, ctx_.namesOf(DeclKind::Primitive),
                 {}, ctx_.otherKindHint(call.callee.text, DeclKind::Primitive));
    for (const ast::ExprPtr& a : call.args)
      if (a) infer(*a);
    return t;
  }
  const model::Primitive& primitive = ctx_.domain.primitives[*index];
  bool ok = true;
  if (as_step && primitive.result) {
    ctx_.diags.report(DiagnosticKind::ValuePrimitiveAsStep, call.callee.span,
                      {call.callee.text, model::valueKindName(*primitive.result)})
        .hint = "use it as an argument, e.g. reach(r, " + call.callee.text + "(...), yaw)";
    ok = false;
  } else if (!as_step && !primitive.result) {
    ctx_.diags.report(DiagnosticKind::PrimitiveHasNoValue, call.callee.span, {call.callee.text});
    ok = false;
  }
  auto args = arguments(call, *index);
  if (!ok || !args) return t;
  t.expr.kind = PolicyExpr::Kind::Call;
  t.expr.index = *index;
  t.expr.args = std::move(*args);
  if (primitive.result) {
    t.tag = Tag::Value;
    t.value = t.expr.result = *primitive.result;
  } else {
    t.tag = Tag::Value;  // a step: it has no value, but it checked fine
  }
  return t;
}

PolicyExprChecker::Typed PolicyExprChecker::inferTuple(const ast::TupleExpr& e) {
  Typed t;
  t.expr.span = e.span;
  t.expr.kind = PolicyExpr::Kind::Tuple;
  bool ok = true;
  for (const ast::ExprPtr& element : e.elements) {
    if (!element) return t;
    Typed x = infer(*element);
    // Points are (x, y, z) in metres, so bare numbers are fine here (as in `at`).
    if (x.tag == Tag::BareNumber) {
      x.expr.quantity = x.expr.result = ValueKind::Length;
    } else if (x.tag == Tag::Value && x.value != ValueKind::Length) {
      ctx_.diags.report(DiagnosticKind::UnitMismatch, element->span(),
                        {"a length", withArticle(x.value)});
      ok = false;
    } else if (x.tag != Tag::Value) {
      if (x.tag == Tag::Object)
        ctx_.diags.report(DiagnosticKind::UnitMismatch, element->span(),
                          {"a length", "an object"});
      ok = false;
    }
    t.expr.args.push_back(std::move(x.expr));
  }
  if (e.elements.size() != 3) {
    ctx_.diags.report(DiagnosticKind::UnitMismatch, e.span,
                      {"a point (x, y, z)",
                       "a tuple of " + std::to_string(e.elements.size()) + " element(s)"})
        .hint = "a point has three coordinates";
    ok = false;
  }
  if (ok) {
    t.tag = Tag::Value;
    t.value = t.expr.result = ValueKind::Point;
  }
  return t;
}

std::optional<model::PolicyStep> PolicyExprChecker::step(const ast::CallExpr& call) {
  Typed t = inferCall(call, true);
  if (t.tag == Tag::Error) return std::nullopt;
  model::PolicyStep step;
  step.primitive = t.expr.index;
  step.args = std::move(t.expr.args);
  step.span = call.span;
  return step;
}

}  // namespace btgc::check
