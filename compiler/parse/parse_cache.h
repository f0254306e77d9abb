// ParseCache: what Parse() remembers between parses of the same files, so that parsing a file
// again after an edit lexes only the bytes around the change and parses only the top-level
// declarations whose tokens changed; every other declaration is a copy of the one parsed before,
// its spans moved. The AST and the diagnostics are exactly those of Parse() without a cache.
//
// The caller owns it and passes it in ParseOptions::cache (the language server keeps one per open
// document, through CheckOptions::parse_cache); one cache may serve several files (a root and its
// imports). Not thread-safe: one Parse() at a time. See docs/decisions/010-language-server.md.
#pragma once

#include <cstddef>
#include <memory>

namespace btgc {

namespace parse {
class ParseMemory;
}

class ParseCache {
 public:
  ParseCache();
  ~ParseCache();
  ParseCache(const ParseCache&) = delete;
  ParseCache& operator=(const ParseCache&) = delete;

  // Forgets everything no Parse() used since the previous call (earlier versions of a file, its
  // declarations as they were before an edit). Call it after each analysis: the cache then holds
  // what the latest one needed, and memory follows the files' size, not the editing history.
  void dropUnused();

  // Counts since construction, for tests and benchmarks.
  struct Stats {
    std::size_t relexed = 0;              // parses that lexed only around a change
    std::size_t declarations_reused = 0;  // declarations copied instead of parsed
    std::size_t declarations_parsed = 0;  // declarations parsed (each may be reused later)
  };
  Stats stats() const;

  parse::ParseMemory& memory() { return *memory_; }  // for Parse()

 private:
  std::unique_ptr<parse::ParseMemory> memory_;
};

}  // namespace btgc
