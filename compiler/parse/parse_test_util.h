// Test helpers: parse a string or a repository file and look at the result.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "compiler/ast/ast.h"
#include "compiler/parse/parse.h"

namespace btgc::parse::testing {

struct Parsed {
  SourceMap sources;
  FileId id = kNoFile;
  DiagnosticSink diagnostics;
  ast::File ast;

  static Parsed text(std::string source, ParseOptions options = {}) {
    Parsed p;
    p.id = p.sources.add("test.btg", std::move(source));
    p.ast = Parse(p.sources, p.id, options, p.diagnostics);
    return p;
  }
  static Parsed file(const std::string& relative) {
    std::ifstream in(std::string(BTGC_SOURCE_ROOT) + "/" + relative, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    Parsed p;
    p.id = p.sources.add(relative, buffer.str());
    p.ast = Parse(p.sources, p.id, ParseOptions{}, p.diagnostics);
    return p;
  }

  // "line:col: E013 message" for each diagnostic, one per line, in location order.
  std::string messages() {
    diagnostics.sortByLocation();
    std::string out;
    for (const Diagnostic& d : diagnostics.diagnostics()) {
      LineCol lc = sources.file(d.span.file).lineCol(d.span.begin);
      out += std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": " + info(d.kind).code +
             " " + d.message + "\n";
    }
    return out;
  }
  // Every diagnostic points into the file: at a real character that is not a line break (so
  // never past the end of a line or of the file), or at offset 0 of an empty file.
  bool spansAreValid() const {
    const std::string& text = sources.file(id).text();
    for (const Diagnostic& d : diagnostics.diagnostics()) {
      const Span s = d.span;
      if (s.file != id) return false;
      if (text.empty() ? (s.begin != 0 || s.end != 0)
                       : (s.begin >= s.end || s.end > text.size() || text[s.begin] == '\n'))
        return false;
    }
    return true;
  }
  std::size_t count(DiagnosticKind kind) const {
    std::size_t n = 0;
    for (const Diagnostic& d : diagnostics.diagnostics()) n += d.kind == kind;
    return n;
  }
  std::string where(Span s) const {
    LineCol lc = sources.file(s.file).lineCol(s.begin);
    return std::to_string(lc.line) + ":" + std::to_string(lc.column);
  }
  std::string dump() const { return ast::dump(ast, sources); }
};

}  // namespace btgc::parse::testing
