// Sets of facts as word-packed bitsets of a width chosen per task (numFacts() bits, rounded up to
// 64). The search stores thousands of conditions back to back in one array, so the operations
// work on raw word pointers; FactSet is the owning value for everything else.
#pragma once

#include <cstdint>
#include <vector>

#include "compiler/plan/symbolic_task.h"

namespace btgc::plan {

using Word = std::uint64_t;

namespace bits {

inline std::size_t wordsFor(std::size_t facts) { return (facts + 63) / 64; }
inline void set(Word* w, FactId f) { w[f >> 6] |= Word{1} << (f & 63); }
inline void reset(Word* w, FactId f) { w[f >> 6] &= ~(Word{1} << (f & 63)); }
inline bool test(const Word* w, FactId f) { return (w[f >> 6] >> (f & 63)) & 1; }

inline bool isSubset(const Word* a, const Word* b, std::size_t words) {  // a ⊆ b
  for (std::size_t i = 0; i < words; ++i)
    if (a[i] & ~b[i]) return false;
  return true;
}
inline bool intersects(const Word* a, const Word* b, std::size_t words) {
  for (std::size_t i = 0; i < words; ++i)
    if (a[i] & b[i]) return true;
  return false;
}
inline bool equal(const Word* a, const Word* b, std::size_t words) {
  for (std::size_t i = 0; i < words; ++i)
    if (a[i] != b[i]) return false;
  return true;
}
inline std::size_t count(const Word* w, std::size_t words) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < words; ++i) n += static_cast<std::size_t>(__builtin_popcountll(w[i]));
  return n;
}
// |a \ b|
inline std::size_t countMinus(const Word* a, const Word* b, std::size_t words) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < words; ++i)
    n += static_cast<std::size_t>(__builtin_popcountll(a[i] & ~b[i]));
  return n;
}
template <typename Visit>
inline void forEach(const Word* w, std::size_t words, Visit&& visit) {
  for (std::size_t i = 0; i < words; ++i)
    for (Word x = w[i]; x; x &= x - 1)
      visit(static_cast<FactId>(i * 64 + static_cast<std::size_t>(__builtin_ctzll(x))));
}
inline std::size_t hash(const Word* w, std::size_t words) {
  // Every input bit must reach the low bits (tables index by them): multiply, then fold down.
  std::uint64_t h = 0x243f6a8885a308d3ull;
  for (std::size_t i = 0; i < words; ++i) {
    h = (h ^ w[i]) * 0x9e3779b97f4a7c15ull;
    h ^= h >> 32;
  }
  h *= 0xbf58476d1ce4e5b9ull;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

}  // namespace bits

class FactSet {
 public:
  FactSet() = default;
  explicit FactSet(std::size_t facts) : words_(bits::wordsFor(facts), 0) {}
  FactSet(std::size_t facts, const std::vector<FactId>& members) : FactSet(facts) {
    for (FactId f : members) insert(f);
  }
  void insert(FactId f) { bits::set(words_.data(), f); }
  void erase(FactId f) { bits::reset(words_.data(), f); }
  bool contains(FactId f) const { return bits::test(words_.data(), f); }
  bool isSubsetOf(const FactSet& o) const { return bits::isSubset(data(), o.data(), size()); }
  std::size_t count() const { return bits::count(data(), size()); }
  std::vector<FactId> members() const {
    std::vector<FactId> out;
    bits::forEach(data(), size(), [&](FactId f) { out.push_back(f); });
    return out;
  }
  const Word* data() const { return words_.data(); }
  Word* data() { return words_.data(); }
  std::size_t size() const { return words_.size(); }  // in words
  bool operator==(const FactSet& o) const { return words_ == o.words_; }

 private:
  std::vector<Word> words_;
};

}  // namespace btgc::plan
