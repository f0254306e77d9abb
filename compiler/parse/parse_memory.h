// Internal to compiler/parse: the state behind a ParseCache (parse_cache.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/parse/lex.h"
#include "compiler/parse/parse_cache.h"

namespace btgc::parse {

// A top-level declaration of a file being parsed: tokens [begin, end) of `tokens`.
struct DeclarationText {
  const std::string& text;
  const std::vector<Token>& tokens;
  std::size_t begin = 0, end = 0;
  std::uint64_t hash = 0;  // of its bytes and its tokens relative to its first byte
};

class ParseMemory {
 public:
  // Lex(), or Relex() from the last clean lexing of the same path.
  LexedFile lex(const SourceFile& source, FileId file, DiagnosticSink& diagnostics);

  DeclarationText declaration(const std::string& text, const std::vector<Token>& tokens,
                              std::size_t begin, std::size_t end) const;
  // The declaration as parsed before from the same tokens, moved to where it is now.
  std::optional<ast::TopLevel> reuse(const DeclarationText& d, FileId file);
  // `parsed` came from `d` without any diagnostic.
  void remember(const DeclarationText& d, const ast::TopLevel& parsed);

  void dropUnused();
  ParseCache::Stats stats;

 private:
  struct Lexing {  // the last lexing without lexical errors of a path
    std::string text;
    LexedFile lexed;
    std::uint64_t used = 0;
  };
  struct Declaration {
    std::string text;           // its bytes, from its first token's start to its last's end
    std::vector<Token> tokens;  // relative to its first byte
    std::uint32_t begin = 0;    // where it was when parsed: the spans of `parsed` are there
    ast::TopLevel parsed;
    std::uint64_t used = 0;
  };
  bool same(const Declaration& known, const DeclarationText& d) const;

  std::unordered_map<std::string, Lexing> lexings_;  // by path
  std::unordered_multimap<std::uint64_t, Declaration> declarations_;  // by DeclarationText::hash
  std::uint64_t generation_ = 1;
};

}  // namespace btgc::parse
