// Internal to compiler/check: expressions inside policy steps. Each is resolved against the
// template's object parameters and hyperparameters and checked against what the called
// primitive expects: objects by type, values by ValueKind.
#pragma once

#include "compiler/check/check_context.h"

namespace btgc::check {

class PolicyExprChecker {
 public:
  PolicyExprChecker(CheckContext& ctx, const ast::PolicyDecl& decl,
                    const model::PolicyTemplate& policy,
                    const std::vector<bool>& broken_hyperparams, UnknownNames& unknown)
      : ctx_(ctx), decl_(decl), policy_(policy), broken_hyperparams_(broken_hyperparams),
        unknown_(unknown) {}

  // What an expression turned out to be.
  struct Typed {
    model::PolicyExpr expr;
    enum class Tag : std::uint8_t { Error, Object, Value, BareNumber } tag = Tag::Error;
    model::TypeId object = 0;
    model::ValueKind value = model::ValueKind::Scalar;
  };

  // A step `prim(args);`: an action primitive (one without a result). nullopt on errors.
  std::optional<model::PolicyStep> step(const ast::CallExpr& call);

 private:
  Typed infer(const ast::Expr& e);
  Typed inferName(const ast::NameExpr& e);
  Typed inferKeypoint(const ast::KeypointExpr& e);
  Typed inferCall(const ast::CallExpr& e, bool as_step);
  Typed inferTuple(const ast::TupleExpr& e);
  // Infers `e` and checks it against parameter `param` of `callee` (E042 / E044).
  Typed argument(const ast::Expr& e, const model::Parameter& param, const std::string& callee);
  // The arguments of a call of primitive `index`, with the arity check (E041).
  std::optional<std::vector<model::PolicyExpr>> arguments(const ast::CallExpr& call,
                                                          model::PrimitiveId index);
  std::string typedName(const Typed& t) const;
  std::string contextName() const { return "policy template '" + decl_.name.text + "'"; }
  std::vector<std::string> parameterNames() const;

  CheckContext& ctx_;
  const ast::PolicyDecl& decl_;
  const model::PolicyTemplate& policy_;
  // Hyperparameters whose kind did not check: their uses are not checked again.
  const std::vector<bool>& broken_hyperparams_;
  UnknownNames& unknown_;
};

}  // namespace btgc::check
