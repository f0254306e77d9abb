#include "compiler/parse/build_ast.h"

#include <charconv>
#include <cmath>

#include "BtgParser.h"

namespace btgc::parse {
namespace {

using grammar::BtgParser;

class AstBuilder {
 public:
  AstBuilder(const std::string& text, FileId file, DiagnosticSink& diagnostics)
      : text_(text), file_(file), diagnostics_(diagnostics) {}

  void topDecl(BtgParser::TopDeclContext* ctx, ast::File& out) {
    if (auto* d = ctx->domainDecl()) return domain(d, out);
    if (auto* d = ctx->importDecl()) {
      out.imports.push_back({stringValue(d->STRING()->getSymbol()), span(d)});
      return;
    }
    ast::TopLevel top{declaration(ctx), std::nullopt};
    out.decls.push_back(std::move(top));
  }

 private:
  // ---------- spans and tokens

  Span span(antlr4::Token* t) const {
    auto begin = static_cast<std::uint32_t>(t->getStartIndex());
    return Span{file_, begin, static_cast<std::uint32_t>(t->getStopIndex() + 1)};
  }
  Span span(antlr4::tree::TerminalNode* n) const { return span(n->getSymbol()); }
  Span span(antlr4::ParserRuleContext* ctx) const {
    Span s = span(ctx->getStart());
    if (ctx->getStop() != nullptr && ctx->getStop()->getStopIndex() + 1 > s.begin &&
        ctx->getStop()->getTokenIndex() >= ctx->getStart()->getTokenIndex())
      s.end = static_cast<std::uint32_t>(ctx->getStop()->getStopIndex() + 1);
    else
      s.end = s.begin;  // a rule that matched nothing (an empty literal list)
    return s;
  }
  std::string text(antlr4::Token* t) const {
    Span s = span(t);
    return text_.substr(s.begin, s.end - s.begin);
  }
  ast::Name name(BtgParser::NameContext* ctx) const { return {text(ctx->getStart()), span(ctx)}; }
  std::vector<ast::Name> names(const std::vector<BtgParser::NameContext*>& list) const {
    std::vector<ast::Name> out;
    for (auto* n : list) out.push_back(name(n));
    return out;
  }

  void error(Span at, std::string message, std::string hint = {}) {
    diagnostics_.report(DiagnosticKind::SyntaxError, at, {std::move(message)}).hint = std::move(hint);
  }

  // Only \" and \\ are escapes; anything else after a backslash is reported and kept as written.
  std::string stringValue(antlr4::Token* t) {
    Span s = span(t);
    const bool closed = s.end - s.begin >= 2 && !unterminated(s);
    std::string out;
    for (std::uint32_t i = s.begin + 1; i < s.end - (closed ? 1 : 0); ++i) {
      char ch = text_[i];
      if (ch == '\\' && i + 1 < s.end) {
        char next = text_[i + 1];
        if (next == '"' || next == '\\') {
          out += next;
          ++i;
          continue;
        }
        error(Span{file_, i, i + 2}, "unknown escape sequence '\\" + std::string(1, next) + "' in a string",
              "only \\\" and \\\\ are escapes; write other characters as they are");
      }
      out += ch;
    }
    return out;
  }
  // An unterminated string token ends without its closing quote (or with an escaped one).
  bool unterminated(Span s) const {
    if (text_[s.end - 1] != '"') return true;
    std::uint32_t backslashes = 0;
    for (std::uint32_t i = s.end - 1; i > s.begin + 1 && text_[i - 1] == '\\'; --i) ++backslashes;
    return backslashes % 2 == 1;
  }

  ast::NumberExpr number(antlr4::Token* t) {
    ast::NumberExpr n;
    n.span = span(t);
    const char* first = text_.data() + n.span.begin;
    const char* last = text_.data() + n.span.end;
    auto [end, ec] = std::from_chars(first, last, n.value, std::chars_format::general);
    if (ec == std::errc::result_out_of_range || !std::isfinite(n.value)) {
      error(n.span, "number '" + std::string(first, last) + "' is out of range");
      n.value = 0;
    }
    // from_chars stops where the lexer's NUMBER part stopped: the rest is the unit.
    n.unit.assign(end, last);
    return n;
  }

  // ---------- declarations

  void domain(BtgParser::DomainDeclContext* d, ast::File& out) {
    ast::Name n = name(d->name());
    if (out.domain) {
      error(n.span, "a file declares its domain once; it is already '" + out.domain->text + "'");
      return;
    }
    out.domain = std::move(n);
  }

  ast::Decl declaration(BtgParser::TopDeclContext* ctx) {
    if (auto* d = ctx->typeDecl()) return typeDecl(d);
    if (auto* d = ctx->senseDecl()) return ast::SenseDecl{name(d->name()), params(d->params()), span(d)};
    if (auto* d = ctx->primitiveDecl()) {
      ast::PrimitiveDecl p{name(d->name(0)), params(d->params()), std::nullopt, span(d)};
      if (d->result) p.result = name(d->result);
      return p;
    }
    if (auto* d = ctx->predicateDecl()) return predicateDecl(d);
    if (auto* d = ctx->actionDecl()) return actionDecl(d);
    if (auto* d = ctx->policyDecl()) return policyDecl(d);
    if (auto* d = ctx->sceneDecl()) return sceneDecl(d);
    return taskSetDecl(ctx->taskSetDecl());
  }

  ast::TypeDecl typeDecl(BtgParser::TypeDeclContext* d) {
    ast::TypeDecl t;
    t.names = names(d->names);
    if (d->parent) t.parent = name(d->parent);
    t.keypoints = names(d->keypoints);
    t.span = span(d);
    return t;
  }

  std::vector<ast::Param> params(BtgParser::ParamsContext* ctx) {
    std::vector<ast::Param> out;
    if (ctx == nullptr) return out;
    for (auto* p : ctx->param()) out.push_back({name(p->name(0)), name(p->type), span(p)});
    return out;
  }

  ast::PredicateDecl predicateDecl(BtgParser::PredicateDeclContext* d) {
    ast::PredicateDecl p{name(d->name()), params(d->params()), std::nullopt, span(d)};
    if (auto* b = d->senseBinding()) {
      p.sense = ast::SenseBinding{name(b->name(0)), names(b->args), span(b)};
    }
    return p;
  }

  // ---------- actions

  ast::Literal literal(BtgParser::LiteralContext* ctx) {
    ast::Literal l;
    l.negated = ctx->negated != nullptr;
    l.predicate = name(ctx->predicate);
    for (auto* term : ctx->term()) {
      if (term->WILDCARD())
        l.args.push_back({{"_", span(term)}, true});
      else
        l.args.push_back({name(term->name()), false});
    }
    l.span = span(ctx);
    return l;
  }

  ast::ActionDecl actionDecl(BtgParser::ActionDeclContext* d) {
    ast::ActionDecl a;
    a.name = name(d->name());
    a.params = params(d->params());
    a.span = span(d);
    std::optional<Span> policy_clause;  // the first `policy:` clause
    for (auto* clause : d->clause()) {
      if (auto* c = dynamic_cast<BtgParser::LiteralClauseContext*>(clause)) {
        const std::string kind = text(c->kind);
        std::optional<ast::LiteralList>& slot = kind == "pre" ? a.pre : kind == "add" ? a.add : a.del;
        if (slot) {
          duplicateClause(c->kind, kind, a.name.text, slot->span);
          continue;
        }
        ast::LiteralList list;
        list.hole = c->literalList()->hole != nullptr;
        for (auto* l : c->literalList()->literal()) list.literals.push_back(literal(l));
        list.span = span(c);
        slot = std::move(list);
      } else if (auto* c = dynamic_cast<BtgParser::PolicyClauseContext*>(clause)) {
        if (policy_clause) {
          duplicateClause(c->POLICY()->getSymbol(), "policy", a.name.text, *policy_clause);
          continue;
        }
        policy_clause = span(c);
        a.policies = names(c->policies);
      } else if (auto* c = dynamic_cast<BtgParser::CostClauseContext*>(clause)) {
        if (a.cost) {
          duplicateClause(c->COST()->getSymbol(), "cost", a.name.text, a.cost_span);
          continue;
        }
        a.cost = number(c->NUMBER()->getSymbol()).value;
        a.cost_span = span(c);
      }
    }
    return a;
  }

  void duplicateClause(antlr4::Token* keyword, const std::string& kind, const std::string& action,
                       Span first) {
    Diagnostic& d = diagnostics_.report(DiagnosticKind::DuplicateClause, span(keyword), {kind, action});
    d.hint = "merge them into one clause; the first one is used";
    d.notes.push_back({first, "first written here"});
  }

  // ---------- policies and expressions

  ast::CallExpr call(BtgParser::NameContext* callee, BtgParser::CallArgsContext* args, Span whole) {
    ast::CallExpr c;
    c.callee = name(callee);
    for (auto* e : args->args) c.args.push_back(expr(e));
    c.span = whole;
    return c;
  }
  ast::CallExpr call(BtgParser::CallContext* ctx) { return call(ctx->callee, ctx->callArgs(), span(ctx)); }

  ast::ExprPtr expr(BtgParser::ExprContext* ctx) {
    auto out = std::make_unique<ast::Expr>();
    if (auto* e = dynamic_cast<BtgParser::NegateExprContext*>(ctx)) {
      out->node = ast::NegateExpr{expr(e->operand), span(e)};
    } else if (auto* e = dynamic_cast<BtgParser::NameExprContext*>(ctx)) {
      if (e->callArgs())
        out->node = call(e->head, e->callArgs(), span(e));
      else if (e->keypoint)
        out->node = ast::KeypointExpr{name(e->head), name(e->keypoint), span(e)};
      else
        out->node = ast::NameExpr{name(e->head)};
    } else if (auto* e = dynamic_cast<BtgParser::NumberExprContext*>(ctx)) {
      out->node = number(e->NUMBER()->getSymbol());
    } else if (auto* e = dynamic_cast<BtgParser::QuantityExprContext*>(ctx)) {
      out->node = number(e->QUANTITY()->getSymbol());
    } else if (auto* e = dynamic_cast<BtgParser::StringExprContext*>(ctx)) {
      out->node = ast::StringExpr{stringValue(e->STRING()->getSymbol()), span(e)};
    } else if (auto* e = dynamic_cast<BtgParser::TupleExprContext*>(ctx)) {
      if (e->elements.size() == 1) return expr(e->elements[0]);  // (e) is e: no 1-tuples
      ast::TupleExpr t;
      for (auto* element : e->elements) t.elements.push_back(expr(element));
      t.span = span(e);
      out->node = std::move(t);
    }
    return out;
  }

  ast::PolicyDecl policyDecl(BtgParser::PolicyDeclContext* d) {
    ast::PolicyDecl p;
    p.name = name(d->name());
    p.params = params(d->params());
    p.span = span(d);
    for (auto* item : d->policyItem()) {
      if (auto* c = item->call()) {
        p.steps.push_back(call(c));
        continue;
      }
      auto* h = item->hyperParam();
      ast::HyperParamDecl hp;
      hp.name = name(h->name(0));
      hp.kind = name(h->kind);
      if (auto* domain = h->hyperDomain()) {
        if (domain->range)
          hp.range = std::make_pair(expr(domain->lo), expr(domain->hi));
        for (auto* choice : domain->choices) hp.choices.push_back(expr(choice));
      }
      if (h->defaultValue) hp.default_value = expr(h->defaultValue);
      hp.span = span(h);
      p.hyperparams.push_back(std::move(hp));
    }
    return p;
  }

  // ---------- scenes and task sets

  ast::SceneDecl sceneDecl(BtgParser::SceneDeclContext* d) {
    ast::SceneDecl s;
    s.name = name(d->name());
    s.span = span(d);
    for (auto* item : d->sceneItem()) {
      ast::SceneItem i;
      const std::size_t kind = item->kind->getType();
      i.kind = kind == BtgParser::ROBOT     ? ast::SceneItemKind::Robot
             : kind == BtgParser::FIXTURE   ? ast::SceneItemKind::Fixture
                                            : ast::SceneItemKind::Object;
      i.name = name(item->name(0));
      i.type = name(item->type);
      i.shape = call(item->shape);
      if (item->position) i.position = expr(item->position);
      for (auto* prop : item->sceneProp()) {
        ast::SceneProperty p;
        if (auto* k = dynamic_cast<BtgParser::KeypointPropContext*>(prop)) {
          p.key = {"keypoint", span(k->KEYPOINT())};
          p.sub_name = name(k->name());
          p.value = expr(k->value);
        } else {
          auto* v = static_cast<BtgParser::ValuePropContext*>(prop);
          p.key = name(v->key);
          p.value = expr(v->value);
        }
        p.span = span(prop);
        i.properties.push_back(std::move(p));
      }
      i.span = span(item);
      s.items.push_back(std::move(i));
    }
    return s;
  }

  ast::TaskSetDecl taskSetDecl(BtgParser::TaskSetDeclContext* d) {
    ast::TaskSetDecl t;
    t.name = name(d->name(0));
    if (d->scene) t.scene = name(d->scene);
    t.span = span(d);
    for (auto* item : d->taskSetItem()) {
      if (auto* o = item->objectsClause()) {
        t.objects.push_back({names(o->names), name(o->type), span(o)});
      } else if (auto* init = item->initClause()) {
        for (auto* l : init->literal()) t.init.push_back(literal(l));
        t.init_span = Span::cover(t.init_span, span(init));
      } else if (auto* task = item->taskDecl()) {
        ast::TaskDecl td;
        td.name = name(task->name());
        for (auto* l : task->literal()) td.goal.push_back(literal(l));
        td.span = span(task);
        t.tasks.push_back(std::move(td));
      }
    }
    return t;
  }

  const std::string& text_;
  FileId file_;
  DiagnosticSink& diagnostics_;
};

}  // namespace

void addDeclaration(antlr4::ParserRuleContext* chunk, const std::string& text, ast::File& file,
                    DiagnosticSink& diagnostics) {
  auto* c = static_cast<BtgParser::ChunkContext*>(chunk);
  AstBuilder(text, file.file, diagnostics).topDecl(c->topDecl(), file);
}

}  // namespace btgc::parse
