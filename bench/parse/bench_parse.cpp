// Parse/check benchmark: times Parse() alone, Check() (load + parse + imports + resolve + types)
// and Lint() on one file, repeated, and reports the best time of each and the peak RSS. Check runs
// first in each round, so its first time is a cold start, what a CLI user sees: ANTLR builds its
// DFA caches while it parses, and later parses in the process (what the language server sees)
// are faster.
//
//   btgc_bench_parse FILE [--repeat N] [--errors N]   (bench/parse/run.sh generates FILE)
// --errors N: the file is meant to have N errors (the did-you-mean benchmark), not none.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "compiler/check/check.h"
#include "compiler/check/lint.h"
#include "compiler/parse/parse.h"

using namespace btgc;

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

long peakRssKilobytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // kilobytes on Linux
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [--repeat N]\n", argv[0]);
    return 2;
  }
  const std::string path = argv[1];
  int repeat = 5;
  long expected_errors = 0;
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--errors") expected_errors = std::atol(argv[i + 1]);
  }

  RealFileSystem fs;
  FileSystem::Status status;
  std::string reason;
  std::optional<std::string> text = fs.read(path, status, reason);
  if (!text) {
    std::fprintf(stderr, "cannot read %s: %s\n", path.c_str(), reason.c_str());
    return 1;
  }
  const std::size_t lines = static_cast<std::size_t>(std::count(text->begin(), text->end(), '\n'));

  CheckOptions check_options;
  check_options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};

  struct Timing {
    double first = -1, best = 1e300;
    void add(double ms) {
      if (first < 0) first = ms;
      best = std::min(best, ms);
    }
    bool measured() const { return first >= 0; }
  } parse_time, check_time, lint_time;
  std::size_t declarations = 0, diagnostics = 0, errors = 0;
  for (int round = 0; round < repeat; ++round) {
    {
      SourceMap sources;
      DiagnosticSink sink;
      auto start = Clock::now();
      CheckResult result = Check(path, fs, sources, check_options, sink);
      check_time.add(millisecondsSince(start));
      if (result.domain) {
        start = Clock::now();
        Lint(*result.domain, result.files, LintOptions{}, sink);
        lint_time.add(millisecondsSince(start));
      }
      diagnostics = sink.diagnostics().size();
      errors = sink.errorCount();
    }
    SourceMap sources;
    FileId file = sources.add(path, *text);
    DiagnosticSink sink;
    auto start = Clock::now();
    ast::File ast = Parse(sources, file, ParseOptions{}, sink);
    parse_time.add(millisecondsSince(start));
    declarations = ast.decls.size();
  }

  std::printf("file           %s\n", path.c_str());
  std::printf("size           %zu lines, %.1f MB, %zu declarations\n", lines,
              static_cast<double>(text->size()) / (1 << 20), declarations);
  std::printf("check          %8.1f ms cold, %8.1f ms best of %d   (load, parse, imports, "
              "resolve, types)\n", check_time.first, check_time.best, repeat);
  std::printf("parse          %8.1f ms best (%.0f lines/s)\n", parse_time.best,
              lines / (parse_time.best / 1e3));
  if (lint_time.measured()) std::printf("lint           %8.1f ms best\n", lint_time.best);
  std::printf("peak RSS       %8.1f MB\n", peakRssKilobytes() / 1024.0);
  std::printf("diagnostics    %zu errors, %zu lint warnings (the domain is synthetic, not sensible)\n",
              errors, diagnostics - errors);
  // The generated domain is valid (or has exactly the errors it was written with): anything else
  // means the checker (or the generator) is wrong.
  return errors == static_cast<std::size_t>(expected_errors) ? 0 : 1;
}
