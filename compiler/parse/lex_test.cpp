#include <doctest/doctest.h>

#include <string>

#include "compiler/parse/lex.h"

using namespace btgc;
using btgc::parse::Lex;
using btgc::parse::LexedFile;

namespace {

struct Lexed {
  SourceFile source;
  DiagnosticSink diagnostics;
  LexedFile result;
  explicit Lexed(std::string text) : source("test.btg", std::move(text)) {
    result = Lex(source, 0, diagnostics);
  }
  // The text of each significant token, separated by spaces.
  std::string tokens() const {
    std::string out;
    for (const auto& t : result.tokens)
      out += (out.empty() ? "" : " ") + source.text().substr(t.begin, t.end - t.begin);
    return out;
  }
  std::string codes() const {
    std::string out;
    for (const Diagnostic& d : diagnostics.diagnostics()) {
      LineCol lc = source.lineCol(d.span.begin);
      out += std::string(info(d.kind).code) + "@" + std::to_string(lc.line) + ":" +
             std::to_string(lc.column) + " ";
    }
    return out;
  }
};

}  // namespace

TEST_CASE("numbers, quantities, names and the wildcard") {
  Lexed l("4cm 90deg 0.1kg 2s 1e5 1e-3m 2em 3 _ _x x_1 -2");
  CHECK(l.tokens() == "4cm 90deg 0.1kg 2s 1e5 1e-3m 2em 3 _ _x x_1 - 2");
  CHECK(l.codes() == "");
}

TEST_CASE("token offsets are byte offsets, also after multi-byte characters") {
  Lexed l("// ✓ é\n/* 😀 */ type \"ü\" x;");
  REQUIRE(l.result.tokens.size() == 4);
  // "// ✓ é\n" is 10 bytes, "/* 😀 */ " is 11: `type` starts at byte 21.
  CHECK(l.result.tokens[0].begin == 21);
  CHECK(l.result.tokens[1].begin == 26);  // the string "ü" spans 4 bytes
  CHECK(l.result.tokens[1].end == 30);
  CHECK(l.result.tokens[2].begin == 31);
  REQUIRE(l.result.comments.size() == 2);
  CHECK(l.result.comments[0].text == "// ✓ é");
  CHECK(l.result.comments[1].text == "/* 😀 */");
}

TEST_CASE("invalid UTF-8 is reported byte by byte, a few times, then summarised") {
  Lexed l("type a\xFF" "b;");
  CHECK(l.codes() == "E003@1:7 ");
  CHECK(l.tokens() == "type a b ;");  // the bad byte lexes as a space
  CHECK(l.diagnostics.diagnostics()[0].message == "invalid UTF-8 byte 0xFF");

  Lexed many(std::string(20, '\xFE'));
  CHECK(many.diagnostics.diagnostics().size() == parse::kLexicalReportsPerKind + 1);
  CHECK(many.diagnostics.diagnostics().back().message.find("and 14 more") != std::string::npos);
}

TEST_CASE("a leading byte-order mark is ignored") {
  Lexed l("\xEF\xBB\xBFtype a;");
  CHECK(l.codes() == "");
  CHECK(l.tokens() == "type a ;");
}

TEST_CASE("stray characters are reported once each and dropped") {
  Lexed l("type a # é;\x01");
  CHECK(l.codes() == "E010@1:8 E010@1:10 E010@1:13 ");
  CHECK(l.tokens() == "type a ;");
  const auto& d = l.diagnostics.diagnostics();
  CHECK(d[0].message == "unexpected character '#'");
  CHECK(d[0].hint == "comments start with // or /*");
  CHECK(d[1].message == "unexpected character 'é'");  // one diagnostic for its two bytes
  CHECK(d[1].span.end - d[1].span.begin == 2);
  CHECK(d[2].message == "unexpected character 'U+0001'");
  CHECK(l.result.error_offsets.size() == 3);
}

TEST_CASE("pasted typography is named helpfully") {
  Lexed l("import \u201Cx.btg\u201D;\u200Btype a;");
  const auto& d = l.diagnostics.diagnostics();
  REQUIRE(d.size() == 3);
  CHECK(d[0].message == "unexpected character '\u201C'");
  CHECK(d[0].hint == "strings are written in straight double quotes \"...\"");
  CHECK(d[2].message == "unexpected character 'U+200B'");  // a zero-width space is invisible
}

TEST_CASE("unterminated comments and strings") {
  Lexed comment("type a;\n  /* never closed\ntype b;");
  CHECK(comment.codes() == "E011@2:3 ");
  CHECK(comment.diagnostics.diagnostics()[0].span.end - comment.diagnostics.diagnostics()[0].span.begin == 2);
  CHECK(comment.tokens() == "type a ;");
  CHECK(comment.result.comments.size() == 1);

  Lexed string("import \"std/x.btg;\ntype a;");
  CHECK(string.codes() == "E012@1:8 ");
  CHECK(string.tokens() == "import \"std/x.btg; type a ;");  // still a string token, to the line end
  CHECK(string.result.tokens[1].unterminated);

  Lexed escaped("import \"a\\\"b\\\\\";");  // "a\"b\\" is terminated
  CHECK(escaped.codes() == "");
  CHECK(escaped.result.tokens.size() == 3);

  Lexed closer("x /* a **/ y /**/ z /*/ w");
  CHECK(closer.codes() == "E011@1:21 ");
  CHECK(closer.tokens() == "x y z");
}
