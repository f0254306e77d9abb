// Passes 5 and 7: task sets. First their objects (the scene's bodies in order, then `objects`
// clauses), which actions may name as constants; then init and goals, ground literals over them.
#include "compiler/check/check_context.h"

namespace btgc::check {

void checkTaskSetObjects(CheckContext& ctx) {
  for (const auto& [decl, index] : ctx.task_sets) {
    UnknownNames unknown(ctx.diags);
    model::TaskSet& set = ctx.domain.task_sets[index];
    std::vector<Span> declared_at;  // per object, for duplicate notes
    if (decl->scene) {
      if (auto scene = ctx.find(decl->scene->text, DeclKind::Scene)) {
        set.scene = *scene;
        const model::Scene& s = ctx.domain.scenes[*scene];
        for (std::uint32_t i = 0; i < s.bodies.size(); ++i) {
          set.objects.push_back({s.bodies[i].name, s.bodies[i].type, i, s.bodies[i].span});
          declared_at.push_back(s.bodies[i].span);
        }
      } else {
        unknown.add(DiagnosticKind::UnknownScene, *decl->scene, ctx.namesOf(DeclKind::Scene), {},
                    ctx.otherKindHint(decl->scene->text, DeclKind::Scene));
      }
    }
    for (const ast::ObjectDecl& group : decl->objects) {
      model::TypeId type = ctx.resolveObjectType(group.type, unknown);
      for (const ast::Name& name : group.names) {
        Symbol symbol = ctx.intern(name.text);
        if (auto existing = set.findObject(symbol)) {
          ctx.reportDuplicate("object", name, declared_at[*existing]);
          continue;
        }
        set.objects.push_back({symbol, type, model::kNone, name.span});
        declared_at.push_back(name.span);
        ctx.constants.emplace(name.text, type);
      }
    }
  }
}

namespace {

class GroundLiteralChecker {
 public:
  GroundLiteralChecker(CheckContext& ctx, const model::TaskSet& set, UnknownNames& unknown)
      : ctx_(ctx), set_(set), unknown_(unknown) {
    for (const model::Object& o : set.objects) object_names_.push_back(ctx.domain.nameOf(o.name));
  }

  // `where` is "init" or "goals"; negation is allowed in goals only (init is closed-world).
  std::optional<model::GroundLiteral> check(const ast::Literal& lit, bool in_init) {
    if (lit.negated && in_init)
      ctx_.diags.report(DiagnosticKind::NegationNotAllowed, lit.span, {"init"}).hint =
          "init is closed-world: an atom that is not listed is false";
    model::GroundLiteral out;
    out.negated = lit.negated;
    out.span = lit.span;
    bool ok = true;
    for (const ast::Term& t : lit.args) {
      if (t.wildcard) {
        ctx_.diags.report(DiagnosticKind::WildcardNotAllowed, t.name.span).hint =
            "name an object of the task set";
        ok = false;
        continue;
      }
      auto index = set_.findObject(ctx_.domain.symbols.find(t.name.text));
      if (!index) {
        unknown_.add(DiagnosticKind::UnknownObject, t.name, object_names_, {},
                     set_.scene == model::kNone
                         ? "declare it with `objects " + t.name.text + ": TYPE;`"
                         : "add it to the scene or declare it with `objects " + t.name.text +
                               ": TYPE;`");
        ok = false;
        continue;
      }
      out.args.push_back(*index);
    }
    auto predicate = ctx_.resolveLiteralPredicate(lit, unknown_);
    if (!predicate) return std::nullopt;
    out.predicate = *predicate;
    const model::Predicate& p = ctx_.domain.predicates[*predicate];
    if (!ok) return std::nullopt;
    for (std::size_t i = 0; i < out.args.size(); ++i) {
      const model::Object& o = set_.objects[out.args[i]];
      if (ctx_.compatible(o.type, p.params[i].type.object_type)) continue;
      Diagnostic& d = ctx_.diags.report(
          DiagnosticKind::TypeMismatch, lit.args[i].name.span,
          {lit.args[i].name.text, ctx_.typeName(o.type), "predicate '" + lit.predicate.text + "'",
           ctx_.typeName(p.params[i].type.object_type)});
      d.notes.push_back({p.params[i].span, "parameter declared here"});
      d.notes.push_back({o.span, "object declared here"});
      ok = false;
    }
    if (!ok) return std::nullopt;
    return out;
  }

 private:
  CheckContext& ctx_;
  const model::TaskSet& set_;
  UnknownNames& unknown_;
  std::vector<std::string> object_names_;
};

}  // namespace

void checkTaskSetLiterals(CheckContext& ctx) {
  for (const auto& [decl, index] : ctx.task_sets) {
    UnknownNames unknown(ctx.diags);
    model::TaskSet& set = ctx.domain.task_sets[index];
    GroundLiteralChecker literals(ctx, set, unknown);
    for (const ast::Literal& lit : decl->init)
      if (auto g = literals.check(lit, true)) set.init.push_back(std::move(*g));
    for (std::size_t i = 0; i < decl->tasks.size(); ++i) {
      const ast::TaskDecl& t = decl->tasks[i];
      for (std::size_t j = 0; j < i; ++j)
        if (decl->tasks[j].name.text == t.name.text) {
          ctx.reportDuplicate("task", t.name, decl->tasks[j].name.span);
          break;
        }
      model::Task task;
      task.name = ctx.intern(t.name.text);
      task.span = t.name.span;
      for (const ast::Literal& lit : t.goal)
        if (auto g = literals.check(lit, false)) task.goal.push_back(std::move(*g));
      set.tasks.push_back(std::move(task));
    }
  }
}

}  // namespace btgc::check
