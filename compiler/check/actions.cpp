// Pass 6: action models. Literals over the action's parameters (and constant objects), the
// clause rules (`not` in pre only, `_` in del only), policy candidates bound by name, and cost.
#include <algorithm>

#include "compiler/check/check_context.h"

namespace btgc::check {

using model::Term;

namespace {

enum class Clause : std::uint8_t { Pre, Add, Del };
const char* clauseName(Clause c) { return c == Clause::Pre ? "pre" : c == Clause::Add ? "add" : "del"; }

class ActionChecker {
 public:
  ActionChecker(CheckContext& ctx, const ast::ActionDecl& decl, model::ActionSchema& action)
      : ctx_(ctx), decl_(decl), action_(action), unknown_(ctx.diags) {}

  void check() {
    action_.params = ctx_.resolveParams(decl_.params, false, unknown_);
    if (decl_.pre) action_.pre = literals(*decl_.pre, Clause::Pre);
    if (decl_.add) action_.add = literals(*decl_.add, Clause::Add);
    if (decl_.del) action_.del = literals(*decl_.del, Clause::Del);
    policies();
    if (decl_.cost) {
      action_.cost = *decl_.cost;
      if (!(*decl_.cost > 0))
        ctx_.diags.report(DiagnosticKind::NonPositiveCost, decl_.cost_span,
                          {decl_.name.text, model::formatQuantity(*decl_.cost, model::ValueKind::Scalar)})
            .hint = "costs are positive; the planner minimises their sum";
    }
  }

 private:
  model::LiteralSet literals(const ast::LiteralList& list, Clause clause) {
    model::LiteralSet set;
    set.hole = list.hole;
    set.span = list.span;
    for (const ast::Literal& lit : list.literals) {
      auto checked = literal(lit, clause);
      if (!checked) continue;
      bool repeated = false;
      for (const model::Literal& earlier : set.literals)
        if (earlier.negated == checked->negated && model::sameAtomPattern(earlier, *checked)) {
          ctx_.diags.report(DiagnosticKind::DuplicateClause, lit.span,
                            {ctx_.text(lit.span), decl_.name.text})
              .notes.push_back({earlier.span, "first written here"});
          repeated = true;
          break;
        }
      if (!repeated) set.literals.push_back(std::move(*checked));
    }
    return set;
  }

  std::optional<model::Literal> literal(const ast::Literal& lit, Clause clause) {
    if (lit.negated && clause != Clause::Pre) {
      ctx_.diags.report(DiagnosticKind::NegationNotAllowed, lit.span,
                        {std::string(clauseName(clause)) + ":"})
          .hint = clause == Clause::Add ? "to make an atom false, list it in del:"
                                        : "del: already makes its atoms false; drop the 'not'";
    }
    model::Literal out;
    out.negated = lit.negated;
    out.span = lit.span;
    std::vector<model::TypeId> arg_types;
    bool terms_ok = true;
    for (const ast::Term& t : lit.args) {
      model::TypeId type = kErrorType;
      auto term = resolveTerm(t, clause, type);
      terms_ok = terms_ok && term.has_value();
      out.args.push_back(term.value_or(Term{}));
      arg_types.push_back(type);
    }
    auto predicate = ctx_.resolveLiteralPredicate(lit, unknown_);
    if (!predicate) return std::nullopt;
    out.predicate = *predicate;
    const model::Predicate& p = ctx_.domain.predicates[*predicate];
    for (std::size_t i = 0; i < lit.args.size(); ++i) {
      if (ctx_.compatible(arg_types[i], p.params[i].type.object_type)) continue;
      ctx_.diags.report(DiagnosticKind::TypeMismatch, lit.args[i].name.span,
                        {lit.args[i].name.text, ctx_.typeName(arg_types[i]),
                         "predicate '" + lit.predicate.text + "'",
                         ctx_.typeName(p.params[i].type.object_type)})
          .notes.push_back({p.params[i].span, "parameter declared here"});
      terms_ok = false;
    }
    if (!terms_ok) return std::nullopt;
    return out;
  }

  // A parameter, a constant object or `_`; `type` is set to the term's type (kErrorType for
  // `_`, which matches anything).
  std::optional<Term> resolveTerm(const ast::Term& t, Clause clause, model::TypeId& type) {
    if (t.wildcard) {
      if (clause != Clause::Del) {
        ctx_.diags.report(DiagnosticKind::WildcardNotAllowed, t.name.span).hint =
            "'_' deletes every atom that matches; name a parameter instead";
        return std::nullopt;
      }
      return Term{Term::Kind::Wildcard, 0, {}};
    }
    for (std::size_t i = 0; i < decl_.params.size(); ++i)
      if (decl_.params[i].name.text == t.name.text) {
        type = action_.params[i].type.object_type;
        return Term{Term::Kind::Param, static_cast<std::uint32_t>(i), {}};
      }
    auto constant = ctx_.constants.find(t.name.text);
    if (constant != ctx_.constants.end()) {
      type = constant->second;
      return Term{Term::Kind::Constant, 0, ctx_.intern(t.name.text)};
    }
    std::vector<std::string> candidates;
    for (const ast::Param& p : decl_.params) candidates.push_back(p.name.text);
    for (const auto& [name, _] : ctx_.constants) candidates.push_back(name);
    unknown_.add(DiagnosticKind::UnknownVariable, t.name, candidates,
                 {t.name.text, "action '" + decl_.name.text + "'"},
                 "a literal's arguments are the action's parameters or objects of a scene");
    return std::nullopt;
  }

  void policies() {
    for (std::size_t i = 0; i < decl_.policies.size(); ++i) {
      const ast::Name& name = decl_.policies[i];
      bool repeated = false;
      for (std::size_t j = 0; j < i && !repeated; ++j)
        if (decl_.policies[j].text == name.text) {
          ctx_.diags.report(DiagnosticKind::DuplicateClause, name.span, {name.text, decl_.name.text})
              .notes.push_back({decl_.policies[j].span, "first written here"});
          repeated = true;
        }
      if (repeated) continue;
      auto id = ctx_.find(name.text, DeclKind::Policy);
      if (!id) {
        unknown_.add(DiagnosticKind::UnknownPolicy, name, ctx_.namesOf(DeclKind::Policy), {},
                     ctx_.otherKindHint(name.text, DeclKind::Policy));
        continue;
      }
      action_.policies.push_back(*id);
      checkBinding(name, ctx_.domain.policies[*id]);
    }
  }

  // A template's object parameters bind to the action's parameters of the same names.
  void checkBinding(const ast::Name& use, const model::PolicyTemplate& policy) {
    for (const model::Parameter& p : policy.params) {
      const std::string& wanted = ctx_.domain.nameOf(p.name);
      auto it = std::find_if(decl_.params.begin(), decl_.params.end(),
                             [&](const ast::Param& a) { return a.name.text == wanted; });
      if (it == decl_.params.end()) {
        Diagnostic& d = ctx_.diags.report(DiagnosticKind::PolicyParamMissing, use.span,
                                          {use.text, wanted, decl_.name.text});
        d.hint = "policy parameters bind to action parameters by name; rename one of them";
        d.notes.push_back({p.span, "policy parameter declared here"});
        continue;
      }
      const model::Parameter& given = action_.params[it - decl_.params.begin()];
      if (ctx_.compatible(given.type.object_type, p.type.object_type)) continue;
      ctx_.diags.report(DiagnosticKind::TypeMismatch, use.span,
                        {wanted, ctx_.typeName(given.type.object_type),
                         "policy template '" + use.text + "'", ctx_.typeName(p.type.object_type)})
          .notes.push_back({given.span, "action parameter declared here"});
    }
  }

  CheckContext& ctx_;
  const ast::ActionDecl& decl_;
  model::ActionSchema& action_;
  UnknownNames unknown_;  // reports when the checker (one action) is done
};

}  // namespace

void checkActions(CheckContext& ctx) {
  for (const auto& [decl, index] : ctx.actions) ActionChecker(ctx, *decl, ctx.domain.actions[index]).check();
}

}  // namespace btgc::check
