#include <doctest/doctest.h>

#include "compiler/parse/parse_test_util.h"
#include "compiler/parse/syntax_error.h"

using namespace btgc;
using btgc::parse::testing::Parsed;

namespace {
std::string errorsOf(const std::string& source) {
  Parsed p = Parsed::text(source);
  CHECK(p.spansAreValid());
  return p.messages();
}
}  // namespace

TEST_CASE("a missing ';' is reported where it belongs, in words") {
  CHECK(errorsOf("tasks T {\n  task easy: goal On(a, b)\n  task medium: goal On(c, b);\n}\n") ==
        "2:26: E013 expected ';' after the goal of task 'easy'\n");
  CHECK(errorsOf("type block : movable\ntype place;\n") ==
        "1:20: E013 expected ';' after type 'block'\n");
  CHECK(errorsOf("policy p(r: arm) {\n  open(r)\n  close(r);\n}\n") ==
        "2:9: E013 expected ';' after the call to 'open' in policy 'p'\n");
}

TEST_CASE("what was expected is said as what it starts") {
  CHECK(errorsOf("action A(r: arm) {\n  pre: 5;\n}\n") ==
        "2:8: E013 expected a literal such as On(x, s), ';' or '?' after ':' in action 'A', found '5'\n");
  CHECK(errorsOf("tasks T {\n  task t: goal ;\n}\n") ==
        "2:16: E013 expected a literal such as On(x, s) after 'goal' in task 't', found ';'\n");
  CHECK(errorsOf("action A(r: arm) {\n  effect: X(r);\n}\n") ==
        "2:3: E013 expected a clause (pre:, add:, del:, policy: or cost:) or '}' in action 'A', found 'effect'\n");
  CHECK(errorsOf("foo bar;\n") ==
        "1:1: E013 expected a declaration (type, sense, primitive, predicate, action, policy, scene or tasks), found 'foo'\n");
  CHECK(errorsOf("type ;\n") == "1:6: E013 expected a name after 'type', found ';'\n");
  CHECK(errorsOf("action A(r: arm) {\n  pre: On(r x);\n}\n") ==
        "2:13: E013 expected ',' or ')' in the arguments of 'On', found 'x'\n");
  CHECK(errorsOf("policy p() {\n  param a: length in [1cm, ] = 2cm;\n}\n") ==
        "2:28: E013 expected an expression after ',' in policy 'p', found ']'\n");
}

TEST_CASE("hints say how to fix common mistakes") {
  Parsed p = Parsed::text("action Pick(r, x: block) { }\n");
  REQUIRE(p.diagnostics.diagnostics().size() == 1);
  CHECK(p.diagnostics.diagnostics()[0].message ==
        "expected ':' in the parameters of action 'Pick', found ','");
  CHECK(p.diagnostics.diagnostics()[0].hint == "parameters are written name: type, e.g. x: block");
}

TEST_CASE("keywords used as names and stray braces get a hint") {
  Parsed keyword = Parsed::text("policy p() {\n  param in: length;\n}\n");
  REQUIRE(keyword.diagnostics.diagnostics().size() == 1);
  CHECK(keyword.diagnostics.diagnostics()[0].message == "expected a name after 'param' in policy 'p', found 'in'");
  CHECK(keyword.diagnostics.diagnostics()[0].hint == "'in' is a keyword and cannot be a name");
  Parsed brace = Parsed::text("type a;\n}\n");
  REQUIRE(brace.diagnostics.diagnostics().size() == 1);
  CHECK(brace.diagnostics.diagnostics()[0].hint == "this '}' closes nothing; is there one too many?");
}

TEST_CASE("an unclosed brace points at what is missing and notes where it opened") {
  Parsed p = Parsed::text("action A(r: arm) {\n  pre: X(r);\n\nscene s { }\n");
  REQUIRE(p.diagnostics.diagnostics().size() == 1);
  const Diagnostic& d = p.diagnostics.diagnostics()[0];
  CHECK(d.message == "expected a clause (pre:, add:, del:, policy: or cost:) or '}' in action 'A', found 'scene'");
  CHECK(p.where(d.span) == "4:1");
  REQUIRE(d.notes.size() == 1);
  CHECK(p.where(d.notes[0].span) == "1:18");
  CHECK(p.ast.decls.size() == 1);  // the scene after it still parses
}

TEST_CASE("at the end of the file the error points at the last character") {
  CHECK(errorsOf("type a;\naction A(r: arm) {\n  pre: X(r);\n\n\n") ==
        "3:12: E013 expected a clause (pre:, add:, del:, policy: or cost:) or '}' in action 'A', found the end of the file\n");
  CHECK(errorsOf("type") == "1:4: E013 expected a name after 'type', found the end of the file\n");
  CHECK(errorsOf("tasks T { task t: goal On(a)") == "1:28: E013 expected ';' after the goal of task 't'\n");
}

TEST_CASE("one syntax error per declaration, every declaration checked") {
  Parsed p = Parsed::text(
      "type a b;\n"              // error 1
      "type c;\n"                // fine
      "predicate P(x: a) on;\n"  // error 2 (and nothing more from it)
      "action A(r a) { pre X; }\n"  // error 3, the missing ':' after pre is not reported
      "type d;\n");
  CHECK(p.count(DiagnosticKind::SyntaxError) == 3);
  CHECK(p.ast.decls.size() == 2);
  CHECK(p.spansAreValid());
}

TEST_CASE("a lexical error in a declaration is its only error") {
  CHECK(errorsOf("predicate P(x: a) sense é(x);\n") ==
        "1:25: E010 unexpected character 'é'\n");
  CHECK(errorsOf("import \"std/manipulation.btg;\ntype a;\n") ==
        "1:8: E012 unterminated string literal\n");
}

TEST_CASE("the end-of-file position skips trailing blanks and never splits a character") {
  using btgc::parse::endOfFileSpan;
  CHECK(endOfFileSpan("", 0) == Span{0, 0, 0});
  CHECK(endOfFileSpan(" \n\n", 0) == Span{0, 0, 0});
  CHECK(endOfFileSpan("ab\n\n", 0) == Span{0, 1, 2});
  CHECK(endOfFileSpan("a é", 0) == Span{0, 2, 4});
}
