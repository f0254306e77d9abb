#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include "compiler/ast/ast.h"

using namespace btgc;

namespace {
ast::ExprPtr number(double value, std::string unit, Span span) {
  auto e = std::make_unique<ast::Expr>();
  e->node = ast::NumberExpr{value, std::move(unit), span};
  return e;
}
}  // namespace

TEST_CASE("Expr::span is the span of whichever node it holds") {
  ast::Expr name;
  name.node = ast::NameExpr{{"approach", Span{0, 4, 12}}};
  CHECK(name.span() == Span{0, 4, 12});
  CHECK(number(4, "cm", Span{0, 1, 4})->span() == Span{0, 1, 4});
}

TEST_CASE("dump prints one node per line with line:col spans and inline expressions") {
  SourceMap sources;
  FileId id = sources.add("x.btg", "policy p(r: arm) {\n  param d: length in [4cm, 0.25m] = 1e-3m;\n}\n");
  ast::File file;
  file.file = id;
  ast::PolicyDecl policy;
  policy.name = {"p", Span{id, 7, 8}};
  policy.params.push_back({{"r", Span{id, 9, 10}}, {"arm", Span{id, 12, 15}}, Span{id, 9, 15}});
  ast::HyperParamDecl d;
  d.name = {"d", Span{id, 27, 28}};
  d.kind = {"length", Span{id, 30, 36}};
  d.range = std::make_pair(number(4, "cm", Span{id, 41, 44}), number(0.25, "m", Span{id, 46, 51}));
  d.default_value = number(0.001, "m", Span{id, 55, 60});
  d.span = Span{id, 21, 61};
  policy.hyperparams.push_back(std::move(d));
  policy.span = Span{id, 0, 63};
  file.decls.push_back({std::move(policy), ast::DocComment{"Doc.", Span{id, 0, 1}}});
  CHECK(ast::dump(file, sources) ==
        "file x.btg\n"
        "  policy p  1:1-3:2\n"
        "    doc \"Doc.\"  1:1-2\n"
        "    param r: arm  1:10-16\n"
        "    hyperparam d: length in [4cm, 0.25m] = 0.001m  2:3-43\n");
}
