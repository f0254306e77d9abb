#include <doctest/doctest.h>

#include "compiler/parse/comments.h"
#include "compiler/parse/parse_test_util.h"

using namespace btgc;
using btgc::parse::commentBody;
using btgc::parse::suppressionIn;
using btgc::parse::testing::Parsed;

TEST_CASE("comment bodies lose their markers") {
  CHECK(commentBody("// Pick a block.") == "Pick a block.");
  CHECK(commentBody("//no space") == "no space");
  CHECK(commentBody("/* one line */") == "one line");
  CHECK(commentBody("/*\n * first\n * second\n */") == "first\nsecond");
}

TEST_CASE("btg-allow comments become suppressions with their codes") {
  auto s = suppressionIn(ast::Comment{"// btg-allow(W001, W005)", Span{0, 10, 34}});
  REQUIRE(s);
  CHECK(s->codes == std::vector<std::string>{"W001", "W005"});
  CHECK(s->span == Span{0, 10, 34});
  CHECK(suppressionIn(ast::Comment{"/* btg-allow(unused-predicate) */", Span{0, 0, 1}})->codes ==
        std::vector<std::string>{"unused-predicate"});
  CHECK(!suppressionIn(ast::Comment{"// allow everything", Span{0, 0, 1}}));
  CHECK(!suppressionIn(ast::Comment{"// btg-allow()", Span{0, 0, 1}}));
  CHECK(!suppressionIn(ast::Comment{"// btg-allow(W001", Span{0, 0, 1}}));
}

TEST_CASE("every comment is collected in order, with its markers and byte span") {
  Parsed p = Parsed::text("// one\ntype a; /* two */\n// btg-allow(W005)\npredicate P(x: a);\n");
  CHECK(p.messages() == "");
  REQUIRE(p.ast.comments.size() == 3);
  CHECK(p.ast.comments[0].text == "// one");
  CHECK(p.ast.comments[1].text == "/* two */");
  CHECK(p.ast.comments[1].span.begin == 15);
  CHECK(p.ast.comments[1].span.end == 24);
  REQUIRE(p.ast.suppressions.size() == 1);
  CHECK(p.ast.suppressions[0].codes == std::vector<std::string>{"W005"});
  CHECK(p.where(p.ast.suppressions[0].span) == "3:1");
}

TEST_CASE("the comment block right above a declaration is its doc comment") {
  Parsed p = Parsed::text(
      "// Not attached: a blank line follows.\n"
      "\n"
      "// Blocks can be stacked.\n"
      "// They are small.\n"
      "type block;\n"
      "type a; // trailing, belongs to no one\n"
      "type b;\n"
      "/* Boxed\n * doc */\n"
      "type c;\n"
      "// btg-allow(W005)\n"
      "predicate Unused(x: block);\n");
  CHECK(p.messages() == "");
  REQUIRE(p.ast.decls.size() == 5);
  REQUIRE(p.ast.decls[0].doc);
  CHECK(p.ast.decls[0].doc->text == "Blocks can be stacked.\nThey are small.");
  CHECK(p.where(p.ast.decls[0].doc->span) == "3:1");
  CHECK(!p.ast.decls[1].doc);
  CHECK(!p.ast.decls[2].doc);
  REQUIRE(p.ast.decls[3].doc);
  CHECK(p.ast.decls[3].doc->text == "Boxed\ndoc");
  CHECK(!p.ast.decls[4].doc);  // a suppression is not documentation
}

TEST_CASE("doc comments and spans stay right after multi-byte characters") {
  // "é" and "✓" are 2 and 3 bytes: columns count bytes, as everywhere in btgc.
  Parsed p = Parsed::text("// héllo ✓\ntype a; /* ü */ type b;\n// Dök\npredicate P(x: a);\n");
  CHECK(p.messages() == "");
  REQUIRE(p.ast.decls.size() == 3);
  CHECK(p.where(std::get<ast::TypeDecl>(p.ast.decls[0].decl).span) == "2:1");
  CHECK(p.ast.decls[0].doc->text == "héllo ✓");
  CHECK(p.where(std::get<ast::TypeDecl>(p.ast.decls[1].decl).names[0].span) == "2:23");
  CHECK(!p.ast.decls[1].doc);  // the comment trails `type a;` on its line
  const auto& pred = std::get<ast::PredicateDecl>(p.ast.decls[2].decl);
  CHECK(p.where(pred.name.span) == "4:11");
  CHECK(p.ast.decls[2].doc->text == "Dök");
}
