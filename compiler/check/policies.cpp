// Pass 3: policy templates. Object parameters, hyperparameters (kind, range or choices, default,
// all in SI) and the steps, which call primitives.
#include <algorithm>
#include <cmath>

#include "compiler/check/policy_expr.h"
#include "compiler/check/quantity.h"

namespace btgc::check {

using model::ValueKind;

namespace {

bool isHyperParamKind(ValueKind k) {
  return k == ValueKind::Scalar || k == ValueKind::Length || k == ValueKind::Angle ||
         k == ValueKind::Mass || k == ValueKind::Duration;
}

bool sameValue(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

class HyperParamChecker {
 public:
  HyperParamChecker(CheckContext& ctx, const ast::PolicyDecl& decl) : ctx_(ctx), decl_(decl) {}

  // nullopt when the kind is invalid: uses of the hyperparameter are then not checked.
  std::optional<model::HyperParam> check(const ast::HyperParamDecl& h, UnknownNames& unknown) {
    model::HyperParam hp;
    hp.name = ctx_.intern(h.name.text);
    hp.span = h.name.span;
    auto kind = kindOf(h, unknown);
    if (!kind) return std::nullopt;
    hp.kind = *kind;
    if (h.range && h.range->first && h.range->second) {
      auto lo = constantQuantity(ctx_, *h.range->first, hp.kind, BareNumbers::Warn);
      auto hi = constantQuantity(ctx_, *h.range->second, hp.kind, BareNumbers::Warn);
      if (lo && hi) hp.range = std::make_pair(*lo, *hi);
    }
    bool choices_ok = true;
    for (const ast::ExprPtr& c : h.choices) {
      auto v = c ? constantQuantity(ctx_, *c, hp.kind, BareNumbers::Warn) : std::nullopt;
      if (v) hp.choices.push_back(*v);
      else choices_ok = false;
    }
    if (h.default_value) {
      auto v = constantQuantity(ctx_, *h.default_value, hp.kind, BareNumbers::Warn);
      if (!v) return hp;
      hp.default_value = *v;
      checkDefault(h, hp, choices_ok);
    } else if (hp.range) {
      hp.default_value = (hp.range->first + hp.range->second) / 2;
    } else if (!hp.choices.empty()) {
      hp.default_value = hp.choices.front();
    } else if (!h.range && h.choices.empty()) {
      ctx_.diags.report(DiagnosticKind::HyperParamWithoutValue, h.name.span, {h.name.text}).hint =
          "e.g. `param " + h.name.text + ": " + model::valueKindName(hp.kind) + " in [lo, hi];`";
    }
    return hp;
  }

 private:
  std::optional<ValueKind> kindOf(const ast::HyperParamDecl& h, UnknownNames& unknown) {
    auto kind = valueKindFromName(h.kind.text);
    if (kind && isHyperParamKind(*kind)) return kind;
    if (kind || ctx_.find(h.kind.text, DeclKind::Type) || h.kind.text == "object") {
      ctx_.diags.report(DiagnosticKind::InvalidValueKind, h.kind.span,
                        {h.kind.text, "hyperparameter '" + h.name.text + "'"})
          .hint = "a hyperparameter is a scalar, length, angle, mass or duration";
    } else {
      unknown.add(DiagnosticKind::UnknownType, h.kind,
                  {"scalar", "length", "angle", "mass", "duration"});
    }
    return std::nullopt;
  }

  void checkDefault(const ast::HyperParamDecl& h, const model::HyperParam& hp, bool choices_ok) {
    std::string shown;
    bool inside = true;
    if (hp.range) {
      // An empty range (lo > hi) is lint W009; every default would be "outside" it.
      if (hp.range->first > hp.range->second) return;
      inside = (hp.default_value > hp.range->first || sameValue(hp.default_value, hp.range->first)) &&
               (hp.default_value < hp.range->second || sameValue(hp.default_value, hp.range->second));
      shown = "[" + ctx_.text(h.range->first->span()) + ", " + ctx_.text(h.range->second->span()) + "]";
    } else if (!h.choices.empty() && choices_ok) {
      inside = false;
      for (double c : hp.choices) inside = inside || sameValue(c, hp.default_value);
      shown = "{";
      for (std::size_t i = 0; i < h.choices.size(); ++i)
        shown += (i ? ", " : "") + ctx_.text(h.choices[i]->span());
      shown += "}";
    }
    if (inside) return;
    ctx_.diags.report(DiagnosticKind::DefaultOutOfRange, h.default_value->span(),
                      {ctx_.text(h.default_value->span()), h.name.text, shown})
        .hint = hp.range ? "choose a default inside the range, or widen the range"
                         : "choose one of the choices as the default";
  }

  CheckContext& ctx_;
  const ast::PolicyDecl& decl_;
};

}  // namespace

void checkPolicies(CheckContext& ctx) {
  for (const auto& [decl, index] : ctx.policies) {
    UnknownNames unknown(ctx.diags);
    model::PolicyTemplate& policy = ctx.domain.policies[index];
    policy.params = ctx.resolveParams(decl->params, false, unknown);
    HyperParamChecker hyper(ctx, *decl);
    std::vector<bool> broken_hyperparams;
    for (std::size_t i = 0; i < decl->hyperparams.size(); ++i) {
      const ast::HyperParamDecl& h = decl->hyperparams[i];
      for (const ast::Param& p : decl->params)
        if (p.name.text == h.name.text) ctx.reportDuplicate("parameter", h.name, p.name.span);
      for (std::size_t j = 0; j < i; ++j)
        if (decl->hyperparams[j].name.text == h.name.text)
          ctx.reportDuplicate("hyperparameter", h.name, decl->hyperparams[j].name.span);
      auto hp = hyper.check(h, unknown);
      broken_hyperparams.push_back(!hp);
      if (!hp) {
        hp = model::HyperParam{};
        hp->name = ctx.intern(h.name.text);
        hp->span = h.name.span;
      }
      policy.hyperparams.push_back(*hp);
    }
    PolicyExprChecker exprs(ctx, *decl, policy, broken_hyperparams, unknown);
    for (const ast::CallExpr& call : decl->steps)
      if (auto step = exprs.step(call)) policy.steps.push_back(std::move(*step));
  }
}

}  // namespace btgc::check
