// Pass 1: give every top-level declaration of every loaded file its Domain index and enter its
// name into the one namespace of the compilation. Later passes fill in the bodies, so a
// declaration may use names declared after it or in any other file.
#include <type_traits>
#include <variant>

#include "compiler/check/check_context.h"

namespace btgc::check {
namespace {

class NameDeclarer {
 public:
  explicit NameDeclarer(CheckContext& ctx) : ctx_(ctx) {
    // The built-ins are names too: `type object;` or `type length;` would shadow them.
    ctx_.globals["object"] = DeclRef{DeclKind::BuiltinType, 0, Span{}};
    for (const std::string& v : valueKindNames())
      ctx_.globals[v] = DeclRef{DeclKind::ValueKind, 0, Span{}};
    model::Type object;
    object.name = ctx_.intern("object");
    ctx_.domain.types.push_back(object);
  }

  void declare(const ast::Decl& decl) {
    std::visit([&](const auto& d) { declareOne(d); }, decl);
  }

 private:
  // Enters `name`; false (and E030) if the name is taken, in which case the declaration is still
  // checked but can never be referred to.
  bool enter(const ast::Name& name, DeclKind kind, std::uint32_t index) {
    auto [it, inserted] = ctx_.globals.emplace(name.text, DeclRef{kind, index, name.span});
    if (!inserted) ctx_.reportDuplicate(declKindName(kind), name, it->second.span);
    return inserted;
  }

  template <typename Item>
  std::uint32_t append(std::vector<Item>& items, const ast::Name& name) {
    Item item{};
    item.name = ctx_.intern(name.text);
    item.span = name.span;
    items.push_back(std::move(item));
    return static_cast<std::uint32_t>(items.size() - 1);
  }

  void declareOne(const ast::TypeDecl& d) {
    for (const ast::Name& name : d.names) {
      model::TypeId index = append(ctx_.domain.types, name);
      enter(name, DeclKind::Type, index);
      ctx_.types.push_back({&d, &name, index});
    }
  }
  void declareOne(const ast::SenseDecl& d) {
    std::uint32_t i = append(ctx_.domain.senses, d.name);
    enter(d.name, DeclKind::Sense, i);
    ctx_.senses.push_back({&d, i});
  }
  void declareOne(const ast::PrimitiveDecl& d) {
    std::uint32_t i = append(ctx_.domain.primitives, d.name);
    enter(d.name, DeclKind::Primitive, i);
    ctx_.primitives.push_back({&d, i});
  }
  void declareOne(const ast::PredicateDecl& d) {
    std::uint32_t i = append(ctx_.domain.predicates, d.name);
    enter(d.name, DeclKind::Predicate, i);
    ctx_.predicates.push_back({&d, i});
  }
  void declareOne(const ast::ActionDecl& d) {
    std::uint32_t i = append(ctx_.domain.actions, d.name);
    enter(d.name, DeclKind::Action, i);
    ctx_.actions.push_back({&d, i});
  }
  void declareOne(const ast::PolicyDecl& d) {
    std::uint32_t i = append(ctx_.domain.policies, d.name);
    enter(d.name, DeclKind::Policy, i);
    ctx_.policies.push_back({&d, i});
  }
  void declareOne(const ast::SceneDecl& d) {
    std::uint32_t i = append(ctx_.domain.scenes, d.name);
    enter(d.name, DeclKind::Scene, i);
    ctx_.scenes.push_back({&d, i});
  }
  void declareOne(const ast::TaskSetDecl& d) {
    std::uint32_t i = append(ctx_.domain.task_sets, d.name);
    enter(d.name, DeclKind::TaskSet, i);
    ctx_.task_sets.push_back({&d, i});
  }

  CheckContext& ctx_;
};

}  // namespace

void declareNames(CheckContext& ctx, const std::vector<const ast::File*>& files_in_order) {
  NameDeclarer declarer(ctx);
  for (const ast::File* file : files_in_order)
    for (const ast::TopLevel& top : file->decls) declarer.declare(top.decl);
}

}  // namespace btgc::check
