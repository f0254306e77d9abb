// What the editor features navigate: every declaration of a compilation (the root file and its
// imports) and every place a name refers to one. Built from the ASTs, not the checked model, so it
// works on a half-typed file: the parser recovers every declaration it can, and so does this.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/source.h"

namespace btgc::lsp {

enum class SymbolKind {
  Type, Keypoint, Sense, Primitive, Predicate, Action, Policy, Scene, TaskSet, Task, Object,
  Parameter, HyperParam,
};
const char* kindName(SymbolKind kind);  // "predicate", "parameter", ...

inline constexpr std::size_t kNoSymbol = ~std::size_t{0};

struct Symbol {
  SymbolKind kind;
  std::string name;
  Span name_span;             // the name where it is declared
  Span decl_span;             // the whole declaration
  std::string type;           // parameters, objects: their type; types: the parent; primitives: result
  std::vector<std::string> param_types;  // predicates, senses, primitives, actions, policies
  std::string doc;            // the doc comment of a top-level declaration
  std::size_t container = kNoSymbol;  // the declaration a parameter, task or object belongs to
};

struct Occurrence {
  Span span;
  std::size_t symbol;
  bool declaration;
};

class SymbolIndex {
 public:
  SymbolIndex() = default;
  SymbolIndex(const std::vector<ast::File>& files, const SourceMap& sources);

  const std::vector<Symbol>& symbols() const { return symbols_; }
  // The occurrence whose span holds `offset` (or ends at it) in `file`, if any.
  const Occurrence* at(FileId file, std::uint32_t offset) const;
  // Every occurrence of `symbol`, declaration included, in file and offset order.
  std::vector<Occurrence> occurrencesOf(std::size_t symbol) const;
  // The first global declaration of that kind and name.
  std::size_t find(SymbolKind kind, const std::string& name) const;
  // Whether type `sub` is `super` or derives from it (by name; unknown types match anything).
  bool isSubtype(const std::string& sub, const std::string& super) const;
  // The keypoints a type and its ancestors declare.
  std::vector<std::size_t> keypointsOf(const std::string& type) const;

 private:
  friend class IndexBuilder;
  std::vector<Symbol> symbols_;
  std::vector<Occurrence> occurrences_;  // sorted by (file, begin)
};

}  // namespace btgc::lsp
