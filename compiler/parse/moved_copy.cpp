#include "compiler/parse/moved_copy.h"

#include <utility>

namespace btgc::parse {
namespace {

using namespace ast;

// The copy constructor does for every node without an ExprPtr; these copy the rest deeply.
class Copier {
 public:
  ExprPtr copy(const ExprPtr& e) const {
    if (!e) return nullptr;
    auto out = std::make_unique<Expr>();
    out->node = std::visit([this](const auto& n) -> decltype(Expr::node) { return copy(n); }, e->node);
    return out;
  }
  std::vector<ExprPtr> copy(const std::vector<ExprPtr>& list) const {
    std::vector<ExprPtr> out;
    out.reserve(list.size());
    for (const ExprPtr& e : list) out.push_back(copy(e));
    return out;
  }
  NumberExpr copy(const NumberExpr& n) const { return n; }
  NameExpr copy(const NameExpr& n) const { return n; }
  KeypointExpr copy(const KeypointExpr& n) const { return n; }
  StringExpr copy(const StringExpr& n) const { return n; }
  CallExpr copy(const CallExpr& n) const { return CallExpr{n.callee, copy(n.args), n.span}; }
  TupleExpr copy(const TupleExpr& n) const { return TupleExpr{copy(n.elements), n.span}; }
  NegateExpr copy(const NegateExpr& n) const { return NegateExpr{copy(n.operand), n.span}; }

  HyperParamDecl copy(const HyperParamDecl& h) const {
    HyperParamDecl out{h.name, h.kind, std::nullopt, copy(h.choices), copy(h.default_value), h.span};
    if (h.range) out.range.emplace(copy(h.range->first), copy(h.range->second));
    return out;
  }
  PolicyDecl copy(const PolicyDecl& p) const {
    PolicyDecl out{p.name, p.params, {}, {}, p.span};
    for (const HyperParamDecl& h : p.hyperparams) out.hyperparams.push_back(copy(h));
    for (const CallExpr& s : p.steps) out.steps.push_back(copy(s));
    return out;
  }
  SceneProperty copy(const SceneProperty& p) const {
    return SceneProperty{p.key, p.sub_name, copy(p.value), p.span};
  }
  SceneItem copy(const SceneItem& i) const {
    SceneItem out{i.kind, i.name, i.type, copy(i.shape), copy(i.position), {}, i.span};
    for (const SceneProperty& p : i.properties) out.properties.push_back(copy(p));
    return out;
  }
  SceneDecl copy(const SceneDecl& s) const {
    SceneDecl out{s.name, {}, s.span};
    for (const SceneItem& i : s.items) out.items.push_back(copy(i));
    return out;
  }
  template <class CopyableDecl>
  CopyableDecl copy(const CopyableDecl& d) const { return d; }
};

// Calls `on_span` on every span of a declaration. Member functions, so their order is free.
template <class OnSpan>
class SpanWalker {
 public:
  explicit SpanWalker(OnSpan on_span) : on_span_(std::move(on_span)) {}

  void walk(TopLevel& top) {
    std::visit([this](auto& d) { walk(d); }, top.decl);
    if (top.doc) span(top.doc->span);
  }

 private:
  void span(Span& s) { on_span_(s); }
  void walk(Name& n) { span(n.span); }
  template <class T> void walk(std::optional<T>& o) { if (o) walk(*o); }
  template <class T> void walk(std::vector<T>& list) { for (T& x : list) walk(x); }

  void walk(TypeDecl& d) { walk(d.names); walk(d.parent); walk(d.keypoints); span(d.span); }
  void walk(Param& p) { walk(p.name); walk(p.type); span(p.span); }
  void walk(SenseDecl& d) { walk(d.name); walk(d.params); span(d.span); }
  void walk(PrimitiveDecl& d) { walk(d.name); walk(d.params); walk(d.result); span(d.span); }
  void walk(SenseBinding& b) { walk(b.sense); walk(b.args); span(b.span); }
  void walk(PredicateDecl& d) { walk(d.name); walk(d.params); walk(d.sense); span(d.span); }
  void walk(Term& t) { walk(t.name); }
  void walk(Literal& l) { walk(l.predicate); walk(l.args); span(l.span); }
  void walk(LiteralList& l) { walk(l.literals); span(l.span); }
  void walk(ActionDecl& d) {
    walk(d.name); walk(d.params); walk(d.pre); walk(d.add); walk(d.del); walk(d.policies);
    span(d.cost_span); span(d.span);
  }

  void walk(ExprPtr& e) { if (e) std::visit([this](auto& n) { walk(n); }, e->node); }
  void walk(NumberExpr& n) { span(n.span); }
  void walk(NameExpr& n) { walk(n.name); }
  void walk(KeypointExpr& n) { walk(n.object); walk(n.keypoint); span(n.span); }
  void walk(CallExpr& n) { walk(n.callee); walk(n.args); span(n.span); }
  void walk(TupleExpr& n) { walk(n.elements); span(n.span); }
  void walk(StringExpr& n) { span(n.span); }
  void walk(NegateExpr& n) { walk(n.operand); span(n.span); }
  void walk(HyperParamDecl& h) {
    walk(h.name); walk(h.kind);
    if (h.range) { walk(h.range->first); walk(h.range->second); }
    walk(h.choices); walk(h.default_value); span(h.span);
  }
  void walk(PolicyDecl& d) { walk(d.name); walk(d.params); walk(d.hyperparams); walk(d.steps); span(d.span); }

  void walk(SceneProperty& p) { walk(p.key); walk(p.sub_name); walk(p.value); span(p.span); }
  void walk(SceneItem& i) {
    walk(i.name); walk(i.type); walk(i.shape); walk(i.position); walk(i.properties); span(i.span);
  }
  void walk(SceneDecl& d) { walk(d.name); walk(d.items); span(d.span); }

  void walk(TaskDecl& t) { walk(t.name); walk(t.goal); span(t.span); }
  void walk(ObjectDecl& o) { walk(o.names); walk(o.type); span(o.span); }
  void walk(TaskSetDecl& d) {
    walk(d.name); walk(d.scene); walk(d.objects); walk(d.init); span(d.init_span); walk(d.tasks);
    span(d.span);
  }

  OnSpan on_span_;
};

template <class OnSpan>
void forEachSpan(TopLevel& top, OnSpan on_span) {
  SpanWalker<OnSpan>(std::move(on_span)).walk(top);
}

// A field added to one of these must be walked above (a span left unmoved would point into the
// wrong place after an edit); the sizes make the compiler say so on the usual 64-bit libstdc++.
#if defined(__GLIBCXX__) && defined(__x86_64__)
static_assert(sizeof(Name) == 48 && sizeof(DocComment) == 48 && sizeof(TypeDecl) == 120 &&
              sizeof(Param) == 112 && sizeof(SenseDecl) == 88 && sizeof(PrimitiveDecl) == 144 &&
              sizeof(SenseBinding) == 88 && sizeof(PredicateDecl) == 184 && sizeof(Term) == 56 &&
              sizeof(Literal) == 96 && sizeof(LiteralList) == 48 && sizeof(ActionDecl) == 304 &&
              sizeof(NumberExpr) == 56 && sizeof(NameExpr) == 48 && sizeof(KeypointExpr) == 112 &&
              sizeof(CallExpr) == 88 && sizeof(TupleExpr) == 40 && sizeof(StringExpr) == 48 &&
              sizeof(NegateExpr) == 24 && sizeof(Expr) == 120 && sizeof(HyperParamDecl) == 168 &&
              sizeof(PolicyDecl) == 136 && sizeof(SceneProperty) == 128 && sizeof(SceneItem) == 240 &&
              sizeof(SceneDecl) == 88 && sizeof(TaskDecl) == 88 && sizeof(ObjectDecl) == 88 &&
              sizeof(TaskSetDecl) == 208 && sizeof(TopLevel) == 368,
              "an AST node changed: walk its new spans in moved_copy.cpp, then update the sizes");
#endif

}  // namespace

ast::TopLevel movedCopy(const ast::TopLevel& decl, FileId file, std::int64_t delta) {
  ast::TopLevel out{std::visit([](const auto& d) -> ast::Decl { return Copier().copy(d); }, decl.decl),
                    decl.doc};
  forEachSpan(out, [&](Span& s) {
    if (!s.valid()) return;
    s.file = file;
    s.begin = static_cast<std::uint32_t>(s.begin + delta);
    s.end = static_cast<std::uint32_t>(s.end + delta);
  });
  return out;
}

bool spansWithin(const ast::TopLevel& decl, FileId file, std::uint32_t begin, std::uint32_t end) {
  bool within = true;
  // The walker takes a mutable declaration; this one only reads.
  forEachSpan(const_cast<ast::TopLevel&>(decl), [&](Span& s) {
    if (s.valid() && (s.file != file || s.begin < begin || s.end > end || s.begin > s.end)) within = false;
  });
  return within;
}

}  // namespace btgc::parse
