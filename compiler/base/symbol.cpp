#include "compiler/base/symbol.h"

namespace btgc {

SymbolTable::SymbolTable(const SymbolTable& other) : names_(other.names_) {
  for (std::uint32_t i = 0; i < names_.size(); ++i) index_.emplace(std::string_view(names_[i]), i);
}

SymbolTable& SymbolTable::operator=(const SymbolTable& other) {
  if (this != &other) {
    SymbolTable copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Symbol SymbolTable::intern(std::string_view name) {
  auto it = index_.find(name);
  if (it != index_.end()) return Symbol{it->second};
  names_.emplace_back(name);
  auto id = static_cast<std::uint32_t>(names_.size() - 1);
  index_.emplace(std::string_view(names_.back()), id);
  return Symbol{id};
}

Symbol SymbolTable::find(std::string_view name) const {
  auto it = index_.find(name);
  return it == index_.end() ? Symbol{} : Symbol{it->second};
}

}  // namespace btgc
