// Lexing: source bytes -> the significant tokens of a file, plus its comments. Lexical errors
// (E003 invalid UTF-8, E010 stray character, E011 unterminated comment, E012 unterminated
// string) are reported here, and never reach the parser: stray characters are dropped and an
// unterminated string still becomes a STRING token, so each mistake is reported once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/base/source.h"
#include "compiler/diagnostics/diagnostics.h"

namespace btgc::parse {

struct Token {  // 16 bytes: a 10 MB file can hold ten million of them
  std::uint32_t type = 0;   // a grammar::BtgLexer token type
  std::uint32_t begin = 0;  // byte offsets, [begin, end)
  std::uint32_t end = 0;
  bool unterminated = false;  // a STRING without its closing quote (already reported)
};

struct LexedFile {
  std::vector<Token> tokens;             // no comments, whitespace or stray characters
  std::vector<ast::Comment> comments;    // every comment, in order, with its markers
  // Where lexical errors were reported, in order: a declaration holding one reports no syntax
  // error of its own (it would most likely be a consequence).
  std::vector<std::uint32_t> error_offsets;
};

// How many diagnostics of one lexical kind are reported one by one before a single summary.
inline constexpr std::size_t kLexicalReportsPerKind = 5;

LexedFile Lex(const SourceFile& source, FileId file, DiagnosticSink& diagnostics);

// Lexes `source` again after an edit of `old_text`, whose lexing `old` had no lexical errors: only
// the bytes around the change go through the lexer; the tokens and comments before and after them
// are the old ones, moved. The result equals Lex()'s. Returns nullopt, and reports nothing, when
// the new text has a lexical error (Lex() then reports it) or `old` had one.
std::optional<LexedFile> Relex(const SourceFile& source, FileId file, const std::string& old_text,
                               const LexedFile& old);

}  // namespace btgc::parse
