#include <doctest/doctest.h>

#include <sstream>

#include "compiler/driver/driver_context.h"

using namespace btgc;
using namespace btgc::driver;

TEST_CASE("import path: each -I in order, then the stdlib") {
  RealFileSystem fs;
  std::ostringstream out, err;
  DriverEnvironment env;
  DriverContext context{fs, out, err, env};
  CHECK(context.stdlibDir() == std::string(BTGC_SOURCE_ROOT) + "/stdlib");
  env.stdlib_override = "/opt/btg/stdlib";
  CHECK(context.importPaths({"a", "b"}) ==
        std::vector<std::string>{"a", "b", "/opt/btg/stdlib"});
  env.stdlib_override = "";  // BTGC_STDLIB= (empty) means unset
  CHECK(context.stdlibDir() == std::string(BTGC_SOURCE_ROOT) + "/stdlib");
}

TEST_CASE("usage errors name the command and say where help is") {
  RealFileSystem fs;
  std::ostringstream out, err;
  DriverEnvironment env;
  DriverContext context{fs, out, err, env};
  CHECK(context.usageError("lint", "bad flag") == 2);
  CHECK(err.str() == "btgc lint: error: bad flag\nhint: run 'btgc lint --help' for usage\n");
}

TEST_CASE("the reporter counts warnings as errors under --werror and drops allowed kinds") {
  RealFileSystem fs;
  std::ostringstream out, err;
  DriverEnvironment env;
  DriverContext context{fs, out, err, env};
  SourceMap sources;
  FileId file = sources.add("/x/a.btg", "predicate P();\n");
  DiagnosticSink sink;
  sink.report(DiagnosticKind::UnusedPredicate, Span{file, 10, 11}, {"P"});
  sink.report(DiagnosticKind::UnusedPolicy, Span{file, 0, 9}, {"p"});

  CompileOptions options;
  DiagnosticReporter plain(context, options);
  plain.add(sources, sink, "a.btg");
  CHECK(plain.errorCount() == 0);
  CHECK(plain.warningCount() == 2);
  CHECK(plain.exitCode() == ExitCode::Ok);

  options.werror = true;
  options.allowed = {DiagnosticKind::UnusedPolicy};
  DiagnosticReporter strict(context, options);
  strict.add(sources, sink, "a.btg");
  CHECK(strict.errorCount() == 1);
  CHECK(strict.exitCode() == ExitCode::InputErrors);
  CHECK(err.str().find("W006") == err.str().rfind("W006"));  // printed by `plain` only
}

TEST_CASE("the reporter prints paths as given and sorts by position") {
  RealFileSystem fs;
  std::ostringstream out, err;
  DriverEnvironment env;
  env.current_dir = "/work";
  DriverContext context{fs, out, err, env};
  SourceMap sources;
  FileId root = sources.add("/work/dir/a.btg", "type a;\ntype b;\n");
  FileId imported = sources.add("/work/lib/std.btg", "type c;\n");
  DiagnosticSink sink;
  sink.report(DiagnosticKind::SyntaxError, Span{imported, 5, 6}, {"third"});
  sink.report(DiagnosticKind::SyntaxError, Span{root, 13, 14}, {"second"});
  sink.report(DiagnosticKind::SyntaxError, Span{root, 5, 6}, {"first"});
  DiagnosticReporter reporter(context, CompileOptions{});
  reporter.add(sources, sink, "/work/dir/../dir/a.btg");
  std::string text = err.str();
  auto first = text.find("/work/dir/../dir/a.btg:1:6: error[E013]: first");
  auto second = text.find("/work/dir/../dir/a.btg:2:6: error[E013]: second");
  auto third = text.find("lib/std.btg:1:6: error[E013]: third");
  CHECK(first != std::string::npos);
  CHECK(second != std::string::npos);
  CHECK(third != std::string::npos);
  CHECK(first < second);
  CHECK(second < third);
}
