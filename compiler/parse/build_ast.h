// Parse tree -> AST for one top-level declaration. Spans are byte offsets into the file (the
// lexer is fed one code unit per byte, see lex.cpp).
#pragma once

#include <string>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"

namespace antlr4 {
class ParserRuleContext;
}

namespace btgc::parse {

// `chunk` is a BtgParser::ChunkContext that parsed without error. Adds its declaration to `file`
// (domain and imports to their own fields). Reports the few errors the grammar cannot express:
// bad string escapes, numbers out of range, a clause given twice, a second domain.
void addDeclaration(antlr4::ParserRuleContext* chunk, const std::string& text, ast::File& file,
                    DiagnosticSink& diagnostics);

}  // namespace btgc::parse
