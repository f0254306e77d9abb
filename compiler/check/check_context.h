// Internal to compiler/check: the state one Check() run shares between its passes, and the name
// resolution helpers every pass uses. Nothing outside compiler/check includes this header.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"

namespace btgc::check {

// What a top-level name refers to. All top-level declarations share one namespace per
// compilation (docs/decisions/003-checker-model.md).
enum class DeclKind : std::uint8_t {
  Type, Sense, Primitive, Predicate, Action, Policy, Scene, TaskSet, BuiltinType, ValueKind
};
const char* declKindName(DeclKind kind);  // "predicate", "policy template", ...

struct DeclRef {
  DeclKind kind;
  std::uint32_t index = 0;  // into the Domain array of that kind (ValueKind: the enum value)
  Span span;                // invalid for built-ins
};

// A type that did not resolve. It is compatible with every type, so one mistake is reported
// once and not again at every use of the thing it typed.
inline constexpr model::TypeId kErrorType = model::kNone - 1;

// Collects the names of one declaration that did not resolve. Each distinct (kind, name) becomes
// ONE diagnostic at its first use, with a "did you mean" hint, a fix at every use (the fixes of a
// diagnostic form one edit) and an "also used here" note for each later use. The diagnostics are
// reported when the collector goes out of scope, i.e. at the end of the declaration.
class UnknownNames {
 public:
  explicit UnknownNames(DiagnosticSink& sink) : sink_(sink) {}
  UnknownNames(const UnknownNames&) = delete;
  UnknownNames& operator=(const UnknownNames&) = delete;
  ~UnknownNames();

  void add(DiagnosticKind kind, const ast::Name& use, const std::vector<std::string>& candidates,
           std::vector<std::string> args = {}, std::string hint = {});

 private:
  struct Entry {
    DiagnosticKind kind;
    std::string name;
    std::vector<std::string> args;
    std::string hint;
    std::optional<std::string> suggestion;
    std::vector<Span> uses;
  };
  DiagnosticSink& sink_;
  std::vector<Entry> entries_;
  std::map<std::pair<DiagnosticKind, std::string>, std::size_t> index_;  // into entries_
};

// The declarations of the loaded files, in dependency order (a file after its imports), with the
// Domain index each one was given when its name was declared.
template <typename Decl>
struct Declared {
  const Decl* decl;
  std::uint32_t index;
};
struct DeclaredType {  // `type a, b : p;` declares one model type per name
  const ast::TypeDecl* decl;
  const ast::Name* name;
  model::TypeId index;
};

struct CheckContext {
  CheckContext(const SourceMap& s, const FileSystem& f, const CheckOptions& o, DiagnosticSink& d,
               model::Domain& m)
      : sources(s), fs(f), options(o), diags(d), domain(m) {}

  const SourceMap& sources;
  const FileSystem& fs;
  const CheckOptions& options;
  DiagnosticSink& diags;
  model::Domain& domain;  // being built; immutable once Check() returns it

  std::unordered_map<std::string, DeclRef> globals;
  std::vector<DeclaredType> types;
  std::vector<Declared<ast::SenseDecl>> senses;
  std::vector<Declared<ast::PrimitiveDecl>> primitives;
  std::vector<Declared<ast::PredicateDecl>> predicates;
  std::vector<Declared<ast::ActionDecl>> actions;
  std::vector<Declared<ast::PolicyDecl>> policies;
  std::vector<Declared<ast::SceneDecl>> scenes;
  std::vector<Declared<ast::TaskSetDecl>> task_sets;

  // Types whose parent chain is broken (unknown parent, inheritance cycle): like kErrorType,
  // compatible with everything. Indexed by TypeId.
  std::vector<bool> broken_type;
  // Objects that actions may name as constants: every scene body and task-set object, by name
  // (the first declaration of a name gives its type).
  std::map<std::string, model::TypeId> constants;
  // namesOf's lists, and the size of `globals` they were built from (names are only added).
  mutable std::map<DeclKind, std::pair<std::size_t, std::vector<std::string>>> names_of_kind;

  // --- queries
  std::optional<std::uint32_t> find(const std::string& name, DeclKind kind) const;
  // All names of a kind, sorted, for "did you mean". Built once per kind (and again if a
  // declaration was added since): thousands of unknown names each ask for the list.
  const std::vector<std::string>& namesOf(DeclKind kind) const;
  // "'grasped' is a sense, not a predicate" when the name is declared as another kind.
  std::string otherKindHint(const std::string& name, DeclKind wanted) const;
  // Subtyping that treats unresolved and broken types as compatible with everything.
  bool compatible(model::TypeId sub, model::TypeId super) const;
  std::string typeName(model::TypeId type) const;
  std::string paramTypeName(const model::ParamType& type) const;
  std::string text(Span span) const;  // the source text of a span (for messages)
  Symbol intern(const std::string& name) { return domain.symbols.intern(name); }

  // --- resolution, reporting what does not resolve
  // An object type; a value kind is E049, an unknown name E031. Returns kErrorType on failure.
  model::TypeId resolveObjectType(const ast::Name& name, UnknownNames& unknown);
  // A primitive parameter's type: an object type or a value kind.
  std::optional<model::ParamType> resolveParamType(const ast::Name& name, bool values_allowed,
                                                   UnknownNames& unknown);
  // The predicate a literal names, with as many arguments as it declares: an unknown name is
  // E032 (through `unknown`), a wrong count E041 with the declaration as a note.
  std::optional<model::PredicateId> resolveLiteralPredicate(const ast::Literal& lit,
                                                            UnknownNames& unknown);
  // Parameters of a declaration; duplicate names are E030. Unresolved types become kErrorType.
  std::vector<model::Parameter> resolveParams(const std::vector<ast::Param>& params,
                                              bool values_allowed, UnknownNames& unknown);

  // --- reporting helpers
  // E030 with the "previously declared here" note (no note for built-ins).
  void reportDuplicate(const std::string& what, const ast::Name& name, Span previous);
  // A value written without a unit where a quantity is expected (W010, reported by lint).
  void recordBareNumber(double value, model::ValueKind expected, Span span);
};

std::optional<model::ValueKind> valueKindFromName(std::string_view name);
const std::vector<std::string>& valueKindNames();
std::string withArticle(model::ValueKind kind);  // "a length", "an angle"
// The hint and the fix of "did you mean": attached to a diagnostic the caller just reported.
void addDidYouMean(Diagnostic& d, const std::string& suggestion, const std::vector<Span>& uses);

// The passes, in the order Check() runs them (each in its own file).
void declareNames(CheckContext& ctx, const std::vector<const ast::File*>& files_in_order);
void checkTypes(CheckContext& ctx);
void checkSensesPrimitivesPredicates(CheckContext& ctx);
void checkPolicies(CheckContext& ctx);
void checkScenes(CheckContext& ctx);
void checkTaskSetObjects(CheckContext& ctx);
void checkActions(CheckContext& ctx);
void checkTaskSetLiterals(CheckContext& ctx);

}  // namespace btgc::check
