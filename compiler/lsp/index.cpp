#include "compiler/lsp/index.h"

#include <algorithm>
#include <map>

namespace btgc::lsp {

const char* kindName(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::Type: return "type";
    case SymbolKind::Keypoint: return "keypoint";
    case SymbolKind::Sense: return "sense";
    case SymbolKind::Primitive: return "primitive";
    case SymbolKind::Predicate: return "predicate";
    case SymbolKind::Action: return "action";
    case SymbolKind::Policy: return "policy";
    case SymbolKind::Scene: return "scene";
    case SymbolKind::TaskSet: return "tasks";
    case SymbolKind::Task: return "task";
    case SymbolKind::Object: return "object";
    case SymbolKind::Parameter: return "parameter";
    case SymbolKind::HyperParam: return "param";
  }
  return "symbol";
}

// Two passes over the files: declare every global name (so a use may come before its
// declaration, or be in another file), then record the uses, resolving local names (parameters,
// objects) in the scope of their declaration.
class IndexBuilder {
 public:
  explicit IndexBuilder(SymbolIndex& index) : index_(index) {}

  void build(const std::vector<ast::File>& files, std::size_t source_bytes) {
    // About one name every 8 bytes of source, one declaration every 40: no reallocation storms.
    index_.occurrences_.reserve(source_bytes / 8);
    index_.symbols_.reserve(source_bytes / 40);
    for (const ast::File& file : files)
      for (const ast::TopLevel& top : file.decls) std::visit([&](const auto& d) { declare(d, top); }, top.decl);
    for (const ast::File& file : files)
      for (const ast::TopLevel& top : file.decls) std::visit([&](const auto& d) { use(d); }, top.decl);
    std::sort(index_.occurrences_.begin(), index_.occurrences_.end(),
              [](const Occurrence& a, const Occurrence& b) {
                return a.span.file != b.span.file ? a.span.file < b.span.file
                                                  : a.span.begin < b.span.begin;
              });
  }

 private:
  using Scope = std::map<std::string, std::size_t>;

  std::size_t add(SymbolKind kind, const ast::Name& name, Span decl, std::string type = "",
                  std::size_t container = kNoSymbol) {
    std::size_t id = index_.symbols_.size();
    index_.symbols_.push_back({kind, name.text, name.span, decl, std::move(type), {}, "", container});
    index_.occurrences_.push_back({name.span, id, true});
    if (container == kNoSymbol) globals_[{kind, name.text}].push_back(id);
    return id;
  }
  std::size_t global(SymbolKind kind, const std::string& name) const {
    auto it = globals_.find({kind, name});
    return it == globals_.end() ? kNoSymbol : it->second.front();
  }
  void ref(SymbolKind kind, const ast::Name& name) { ref(global(kind, name.text), name.span); }
  void ref(std::size_t symbol, Span span) {
    if (symbol != kNoSymbol && span.valid()) index_.occurrences_.push_back({span, symbol, false});
  }
  void setDoc(std::size_t id, const ast::TopLevel& top) {
    if (top.doc) index_.symbols_[id].doc = top.doc->text;
  }
  std::vector<std::string> typesOf(const std::vector<ast::Param>& params) {
    std::vector<std::string> types;
    for (const ast::Param& p : params) types.push_back(p.type.text);
    return types;
  }

  // ---------- pass 1: globals

  void declare(const ast::TypeDecl& d, const ast::TopLevel& top) {
    for (const ast::Name& n : d.names) {
      std::size_t type = add(SymbolKind::Type, n, d.span, d.parent ? d.parent->text : "");
      setDoc(type, top);
      for (const ast::Name& k : d.keypoints) {
        std::size_t id = index_.symbols_.size();
        index_.symbols_.push_back({SymbolKind::Keypoint, k.text, k.span, d.span, n.text, {}, "", type});
        index_.occurrences_.push_back({k.span, id, true});
      }
    }
  }
  template <typename Decl>
  void declareWithParams(SymbolKind kind, const Decl& d, const ast::TopLevel& top, std::string type = "") {
    std::size_t id = add(kind, d.name, d.span, std::move(type));
    index_.symbols_[id].param_types = typesOf(d.params);
    setDoc(id, top);
    declared_[&d] = id;
  }
  void declare(const ast::SenseDecl& d, const ast::TopLevel& top) { declareWithParams(SymbolKind::Sense, d, top); }
  void declare(const ast::PrimitiveDecl& d, const ast::TopLevel& top) {
    declareWithParams(SymbolKind::Primitive, d, top, d.result ? d.result->text : "");
  }
  void declare(const ast::PredicateDecl& d, const ast::TopLevel& top) { declareWithParams(SymbolKind::Predicate, d, top); }
  void declare(const ast::ActionDecl& d, const ast::TopLevel& top) { declareWithParams(SymbolKind::Action, d, top); }
  void declare(const ast::PolicyDecl& d, const ast::TopLevel& top) { declareWithParams(SymbolKind::Policy, d, top); }
  void declare(const ast::SceneDecl& d, const ast::TopLevel& top) {
    std::size_t id = add(SymbolKind::Scene, d.name, d.span);
    setDoc(id, top);
    declared_[&d] = id;
    Scope& objects = scene_objects_[d.name.text];
    for (const ast::SceneItem& item : d.items) {
      std::size_t object = add(SymbolKind::Object, item.name, item.span, item.type.text, id);
      objects.emplace(item.name.text, object);
    }
  }
  void declare(const ast::TaskSetDecl& d, const ast::TopLevel& top) {
    std::size_t id = add(SymbolKind::TaskSet, d.name, d.span);
    setDoc(id, top);
    declared_[&d] = id;
  }

  // ---------- pass 2: uses

  Scope params(const std::vector<ast::Param>& params, std::size_t container) {
    Scope scope;
    for (const ast::Param& p : params) {
      scope.emplace(p.name.text, add(SymbolKind::Parameter, p.name, p.span, p.type.text, container));
      ref(SymbolKind::Type, p.type);
    }
    return scope;
  }
  void local(const Scope& scope, const ast::Name& name) {
    auto it = scope.find(name.text);
    if (it != scope.end()) ref(it->second, name.span);
  }
  void literal(const ast::Literal& l, const Scope& scope) {
    ref(SymbolKind::Predicate, l.predicate);
    for (const ast::Term& t : l.args)
      if (!t.wildcard) local(scope, t.name);
  }

  void use(const ast::TypeDecl& d) {
    if (d.parent) ref(SymbolKind::Type, *d.parent);
  }
  void use(const ast::SenseDecl& d) { params(d.params, declared_.at(&d)); }
  void use(const ast::PrimitiveDecl& d) {
    params(d.params, declared_.at(&d));
    if (d.result) ref(SymbolKind::Type, *d.result);
  }
  void use(const ast::PredicateDecl& d) {
    Scope scope = params(d.params, declared_.at(&d));
    if (!d.sense) return;
    ref(SymbolKind::Sense, d.sense->sense);
    for (const ast::Name& arg : d.sense->args) local(scope, arg);
  }
  void use(const ast::ActionDecl& d) {
    Scope scope = params(d.params, declared_.at(&d));
    for (const auto* clause : {&d.pre, &d.add, &d.del})
      if (*clause)
        for (const ast::Literal& l : (*clause)->literals) literal(l, scope);
    for (const ast::Name& p : d.policies) ref(SymbolKind::Policy, p);
  }
  void use(const ast::PolicyDecl& d) {
    std::size_t id = declared_.at(&d);
    Scope scope = params(d.params, id);
    for (const ast::HyperParamDecl& h : d.hyperparams)
      scope.emplace(h.name.text, add(SymbolKind::HyperParam, h.name, h.span, h.kind.text, id));
    for (const ast::HyperParamDecl& h : d.hyperparams) {
      if (h.range) {
        expr(*h.range->first, scope);
        expr(*h.range->second, scope);
      }
      for (const ast::ExprPtr& c : h.choices) expr(*c, scope);
      if (h.default_value) expr(*h.default_value, scope);
    }
    for (const ast::CallExpr& step : d.steps) call(step, scope);
  }
  void call(const ast::CallExpr& c, const Scope& scope) {
    ref(SymbolKind::Primitive, c.callee);
    for (const ast::ExprPtr& a : c.args) expr(*a, scope);
  }
  void expr(const ast::Expr& e, const Scope& scope) {
    if (const auto* n = std::get_if<ast::NameExpr>(&e.node)) {
      local(scope, n->name);
    } else if (const auto* k = std::get_if<ast::KeypointExpr>(&e.node)) {
      local(scope, k->object);
      auto it = scope.find(k->object.text);
      if (it == scope.end()) return;
      for (std::size_t kp : index_.keypointsOf(index_.symbols_[it->second].type))
        if (index_.symbols_[kp].name == k->keypoint.text) {
          ref(kp, k->keypoint.span);
          break;
        }
    } else if (const auto* c = std::get_if<ast::CallExpr>(&e.node)) {
      call(*c, scope);
    } else if (const auto* t = std::get_if<ast::TupleExpr>(&e.node)) {
      for (const ast::ExprPtr& x : t->elements) expr(*x, scope);
    } else if (const auto* neg = std::get_if<ast::NegateExpr>(&e.node)) {
      if (neg->operand) expr(*neg->operand, scope);
    }
  }
  void use(const ast::SceneDecl& d) {
    for (const ast::SceneItem& item : d.items) ref(SymbolKind::Type, item.type);
  }
  void use(const ast::TaskSetDecl& d) {
    std::size_t id = declared_.at(&d);
    Scope scope;
    if (d.scene) {
      ref(SymbolKind::Scene, *d.scene);
      auto it = scene_objects_.find(d.scene->text);
      if (it != scene_objects_.end()) scope = it->second;
    }
    for (const ast::ObjectDecl& o : d.objects) {
      ref(SymbolKind::Type, o.type);
      for (const ast::Name& n : o.names)
        scope[n.text] = add(SymbolKind::Object, n, o.span, o.type.text, id);
    }
    for (const ast::Literal& l : d.init) literal(l, scope);
    for (const ast::TaskDecl& t : d.tasks) {
      add(SymbolKind::Task, t.name, t.span, "", id);
      for (const ast::Literal& l : t.goal) literal(l, scope);
    }
  }

  SymbolIndex& index_;
  std::map<std::pair<SymbolKind, std::string>, std::vector<std::size_t>> globals_;
  std::map<const void*, std::size_t> declared_;
  std::map<std::string, Scope> scene_objects_;
};

SymbolIndex::SymbolIndex(const std::vector<ast::File>& files, const SourceMap& sources) {
  std::size_t bytes = 0;
  for (const ast::File& file : files)
    if (file.file < sources.size()) bytes += sources.file(file.file).text().size();
  IndexBuilder(*this).build(files, bytes);
}

const Occurrence* SymbolIndex::at(FileId file, std::uint32_t offset) const {
  auto it = std::upper_bound(occurrences_.begin(), occurrences_.end(), std::make_pair(file, offset),
                             [](const std::pair<FileId, std::uint32_t>& key, const Occurrence& o) {
                               return key.first != o.span.file ? key.first < o.span.file
                                                               : key.second < o.span.begin;
                             });
  // The candidates start at or before `offset`; spans of names never overlap.
  while (it != occurrences_.begin()) {
    --it;
    if (it->span.file != file) return nullptr;
    if (it->span.begin <= offset && offset <= it->span.end) return &*it;
    if (it->span.end < offset) return nullptr;
  }
  return nullptr;
}

std::vector<Occurrence> SymbolIndex::occurrencesOf(std::size_t symbol) const {
  std::vector<Occurrence> found;
  for (const Occurrence& o : occurrences_)
    if (o.symbol == symbol) found.push_back(o);
  return found;
}

std::size_t SymbolIndex::find(SymbolKind kind, const std::string& name) const {
  for (std::size_t i = 0; i < symbols_.size(); ++i)
    if (symbols_[i].kind == kind && symbols_[i].name == name && symbols_[i].container == kNoSymbol)
      return i;
  return kNoSymbol;
}

bool SymbolIndex::isSubtype(const std::string& sub, const std::string& super) const {
  std::string t = sub;
  for (int guard = 0; guard < 64 && !t.empty(); ++guard) {  // a cycle is E040; do not loop on it
    if (t == super) return true;
    std::size_t id = find(SymbolKind::Type, t);
    if (id == kNoSymbol) return true;  // an unknown type: do not hide candidates
    t = symbols_[id].type;
  }
  return false;
}

std::vector<std::size_t> SymbolIndex::keypointsOf(const std::string& type) const {
  std::vector<std::size_t> found;
  std::string t = type;
  for (int guard = 0; guard < 64 && !t.empty(); ++guard) {
    for (std::size_t i = 0; i < symbols_.size(); ++i)
      if (symbols_[i].kind == SymbolKind::Keypoint && symbols_[i].type == t) found.push_back(i);
    std::size_t id = find(SymbolKind::Type, t);
    if (id == kNoSymbol) break;
    t = symbols_[id].type;
  }
  return found;
}

}  // namespace btgc::lsp
