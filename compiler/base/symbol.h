// Interned names. A Symbol is an index into a SymbolTable; equal names have equal symbols, so the
// model, the planner and the runtime compare and hash names as integers.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <unordered_map>

namespace btgc {

struct Symbol {
  std::uint32_t id = ~std::uint32_t{0};
  bool valid() const { return id != ~std::uint32_t{0}; }
  bool operator==(Symbol o) const { return id == o.id; }
  bool operator!=(Symbol o) const { return id != o.id; }
  bool operator<(Symbol o) const { return id < o.id; }
};

class SymbolTable {
 public:
  SymbolTable() = default;
  // A copy has its own index: the index holds views of the names, which must be the copy's.
  SymbolTable(const SymbolTable& other);
  SymbolTable& operator=(const SymbolTable& other);
  SymbolTable(SymbolTable&&) noexcept = default;  // a deque's elements stay where they are
  SymbolTable& operator=(SymbolTable&&) noexcept = default;

  Symbol intern(std::string_view name);
  Symbol find(std::string_view name) const;  // invalid Symbol when never interned
  const std::string& name(Symbol s) const { return names_.at(s.id); }
  std::size_t size() const { return names_.size(); }

 private:
  std::deque<std::string> names_;  // deque: references stay valid as it grows
  std::unordered_map<std::string_view, std::uint32_t> index_;
};

}  // namespace btgc

template <>
struct std::hash<btgc::Symbol> {
  std::size_t operator()(btgc::Symbol s) const noexcept { return s.id; }
};
