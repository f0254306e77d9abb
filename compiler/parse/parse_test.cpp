#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "compiler/parse/parse.h"
#include "compiler/parse/parse_test_util.h"

using namespace btgc;
using btgc::parse::testing::Parsed;

TEST_CASE("the stdlib and the examples parse without diagnostics") {
  for (const char* path : {"stdlib/std/manipulation.btg", "examples/blocks.btg", "examples/cover.btg"}) {
    CAPTURE(path);
    Parsed p = Parsed::file(path);
    CHECK(p.messages() == "");
    CHECK(!p.ast.decls.empty());
  }
}

TEST_CASE("an empty or blank file is an empty AST") {
  for (const char* text : {"", " \n\t\n", "// only a comment", "/* only */\n"}) {
    Parsed p = Parsed::text(text);
    CHECK(p.messages() == "");
    CHECK(p.ast.decls.empty());
  }
}

TEST_CASE("100,000 nested parentheses are one NestingTooDeep, and the next declaration parses") {
  std::string deep = "policy p(r: arm) {\n  open(" + std::string(100000, '(') + ");\n}\ntype a;\n";
  Parsed p = Parsed::text(deep);
  CHECK(p.messages() == "2:70: E014 expression nested deeper than 64 levels\n");
  CHECK(p.ast.decls.size() == 1);
  CHECK(p.spansAreValid());

  // Unary minus recurses without brackets.
  Parsed minus = Parsed::text("policy p(r: arm) { wait(" + std::string(100000, '-') + "1s); }\n");
  CHECK(minus.count(DiagnosticKind::NestingTooDeep) == 1);
  CHECK(minus.diagnostics.diagnostics().size() == 1);

  ParseOptions tight;
  tight.max_nesting = 3;
  CHECK(Parsed::text("policy p() { a(b(c)); }", tight).messages() == "");
  CHECK(Parsed::text("policy p() { a(b(c(d))); }", tight).messages() ==
        "1:19: E014 expression nested deeper than 3 levels\n");
}

TEST_CASE("unbalanced braces cost one declaration each") {
  Parsed p = Parsed::text("action A(r: arm) {\n  pre: X(r);\n\naction B(r: arm) { pre: ; }\n}}}\n)))\ntype t;\n");
  CHECK(p.count(DiagnosticKind::SyntaxError) == 2);  // A is unclosed; `}}} )))` is garbage
  CHECK(p.ast.decls.size() == 1);                     // B; the garbage swallowed `type t`
  CHECK(p.spansAreValid());
}

TEST_CASE("every prefix of an example is a clean parse or clean diagnostics") {
  Parsed whole = Parsed::file("examples/blocks.btg");
  const std::string& text = whole.sources.file(whole.id).text();
  for (std::size_t n = 0; n <= text.size(); n += 7) {
    Parsed p = Parsed::text(text.substr(0, n));
    CAPTURE(n);
    CHECK(p.spansAreValid());
    CHECK(p.count(DiagnosticKind::SyntaxError) <= 1);  // only the one cut declaration
  }
}

TEST_CASE("random bytes and shuffled tokens never crash and always have located diagnostics") {
  std::mt19937 random(20260101);  // fixed seed: reproducible
  for (int round = 0; round < 200; ++round) {
    std::string bytes(random() % 400, '\0');
    for (char& c : bytes) c = static_cast<char>(random() % 256);
    Parsed p = Parsed::text(bytes);
    CAPTURE(round);
    CHECK(p.spansAreValid());
  }
  static const char* kPieces[] = {"action", "A", "(", ")", "{", "}", "[", "]", ":", ";", ",",
                                  "pre", "?", "not", "_", "policy", "sense", "4cm", "-", "1e3",
                                  "\"s\"", "\"", "/*", "*/", "//", "\n", "x.y", "é", "\xFF",
                                  "tasks", "task", "goal", "scene", "object", "at", "=", "->"};
  for (int round = 0; round < 300; ++round) {
    std::string soup;
    for (std::size_t i = random() % 60; i > 0; --i)
      soup += std::string(kPieces[random() % std::size(kPieces)]) + " ";
    Parsed p = Parsed::text(soup);
    CAPTURE(soup);
    CHECK(p.spansAreValid());
  }
}

TEST_CASE("a 10 MB line parses with clean diagnostics") {
  Parsed comment = Parsed::text("// " + std::string(10'000'000, 'x') + "\ntype a;\n");
  CHECK(comment.messages() == "");
  CHECK(comment.ast.decls.size() == 1);

  Parsed name = Parsed::text("type " + std::string(10'000'000, 'x') + "\n");
  CHECK(name.count(DiagnosticKind::SyntaxError) == 1);
  CHECK(name.spansAreValid());
  CHECK(name.diagnostics.diagnostics()[0].message.size() < 200);  // the name is clipped

  std::string init = "tasks T { init: On(a, b)";
  for (int i = 0; i < 200'000; ++i) init += ", On(a, b)";
  Parsed huge = Parsed::text(init + "; }\ntype a;\n");
  CHECK(huge.messages() ==
        "1:1: E013 this declaration is too large to parse: 1400013 tokens, the limit is 1048576\n");
  CHECK(huge.ast.decls.size() == 1);

  std::string many;
  for (int i = 0; i < 100'000; ++i) many += "type a; ";
  Parsed decls = Parsed::text(many + "type");
  CHECK(decls.ast.decls.size() == 100'000);
  CHECK(decls.messages() == "1:800004: E013 expected a name after 'type', found the end of the file\n");
}

TEST_CASE("binary input gives a bounded number of diagnostics") {
  std::mt19937 random(7);
  std::string bytes(1'000'000, '\0');
  for (char& c : bytes) c = static_cast<char>(random() % 256);
  Parsed p = Parsed::text(bytes);
  CHECK(p.spansAreValid());
  CHECK(p.diagnostics.diagnostics().size() < 150);
}

TEST_CASE("a large file of ordinary declarations parses") {
  std::string big;
  for (int i = 0; i < 5000; ++i) {
    std::string n = std::to_string(i);
    big += "action A" + n + "(r: arm, x: block) {\n  pre: HandEmpty(r), On(x, t" + n +
           ");\n  add: Holding(r, x);\n  del: HandEmpty(r);\n  policy: top_grasp;\n}\n";
  }
  Parsed p = Parsed::text(big);
  CHECK(p.messages() == "");
  CHECK(p.ast.decls.size() == 5000);
}
