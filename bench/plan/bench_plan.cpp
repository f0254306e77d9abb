// Planner benchmark (bench/plan/run.sh): expansions, time, expansions per second and memory for
//  (a) the 21 goals of the seven example task sets (examples/*.btg, through the front end);
//  (b) blocks-world towers n = 3..14, 4-operator and 2-operator models, UCS and greedy;
//  (c) random blocks-world instances n = 6, 8, 10 (fixed seeds);
//  (d) a logistics domain with thousands of ground actions.
// Each row is one Plan() call: grounding + analysis + search + tree (the tree in path scope, so
// that the size of an exhaustive explored tree does not dominate the search being measured).
//   btgc_bench_plan [--only a|b|c|d] [--max-seconds S] [--examples DIR] [--no-subsumption]
//                   [--no-mutex]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "compiler/base/file_system.h"
#include "compiler/base/source.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/plan/plan.h"
#include "compiler/plan/testing/benchmark_domains.h"

using namespace btgc;
using namespace btgc::plan;

namespace {

// Ablations (--no-subsumption, --no-mutex): what each pruning is worth.
bool g_subsumption = true;
bool g_mutexes = true;

double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux: KiB
}

struct Row {
  std::string name;
  std::string mode;
  std::size_t ground_actions = 0;
  std::size_t expanded = 0;
  double cost = 0;
  bool solved = false;
  double search_s = 0, total_s = 0;
  double search_mib = 0;
};

void printHeader() {
  std::printf("%-34s %-7s %8s %10s %6s %10s %10s %12s %9s\n", "problem", "search", "actions",
              "expanded", "cost", "search ms", "total ms", "exp/s", "mem MiB");
}

void print(const Row& r) {
  double rate = r.search_s > 0 ? r.expanded / r.search_s : 0;
  char cost[16];
  if (r.solved) std::snprintf(cost, sizeof cost, "%g", r.cost);
  else std::snprintf(cost, sizeof cost, "-");
  std::printf("%-34s %-7s %8zu %10zu %6s %10.3f %10.3f %12.0f %9.1f\n", r.name.c_str(),
              r.mode.c_str(), r.ground_actions, r.expanded, cost, r.search_s * 1e3,
              r.total_s * 1e3, rate, r.search_mib);
  std::fflush(stdout);
}

Row run(const std::string& name, const model::Domain& d, SearchMode mode, double max_seconds) {
  PlanOptions options;
  options.search.mode = mode;
  options.search.subsumption = g_subsumption;
  options.analysis.h2_mutexes = g_mutexes;
  options.tree.scope = TreeScope::Path;
  // An expansion cap derived from the time budget (about 500k expansions per second); a row
  // that hits it shows "-" as its cost.
  if (max_seconds > 0) options.search.max_expansions = static_cast<std::size_t>(max_seconds * 5e5);
  auto start = std::chrono::steady_clock::now();
  PlanResult r = Plan(d, 0, options);
  double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Row row;
  row.name = name;
  row.mode = searchModeName(mode);
  row.ground_actions = r.grounding.actions;
  row.total_s = total;
  row.solved = r.allSolved();
  for (const TaskPlan& t : r.tasks) {
    row.expanded += t.stats.expanded;
    row.cost += t.cost;
    row.search_s += t.stats.seconds;
    row.search_mib = std::max(row.search_mib, t.stats.peak_bytes / 1048576.0);
  }
  return row;
}

void towers(double max_seconds) {
  std::printf("\n(b) blocks-world towers\n");
  printHeader();
  for (SearchMode mode : {SearchMode::Ucs, SearchMode::Greedy}) {
    for (int ops : {4, 2}) {
      for (int n = 3; n <= 14; ++n) {
        model::Domain d = ops == 4 ? testing::blocksFourOpTower(n) : testing::blocksTwoOpTower(n);
        Row row = run(std::to_string(ops) + "-op tower " + std::to_string(n), d, mode, max_seconds);
        print(row);
        if (!row.solved || row.total_s > max_seconds) break;  // the next size would take longer
      }
    }
  }
}

void randomBlocks() {
  std::printf("\n(c) random blocks world (4-op), seeds 1..3\n");
  printHeader();
  for (int n : {6, 8, 10})
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      for (SearchMode mode : {SearchMode::Ucs, SearchMode::AStar, SearchMode::Greedy})
        print(run("random n=" + std::to_string(n) + " seed " + std::to_string(seed),
                  testing::blocksRandom(n, seed), mode, 2));
}

void logisticsRows() {
  std::printf("\n(d) logistics\n");
  printHeader();
  struct Case {
    testing::LogisticsSize size;
    std::vector<SearchMode> modes;
  };
  std::vector<Case> cases = {
      {{3, 3, 1, 2}, {SearchMode::Ucs, SearchMode::AStar, SearchMode::Greedy}},
      {{4, 3, 2, 4}, {SearchMode::AStar, SearchMode::Greedy}},
      {{6, 4, 3, 10}, {SearchMode::Greedy, SearchMode::Weighted}},
      {{10, 5, 4, 20}, {SearchMode::Greedy}},
  };
  for (const Case& c : cases) {
    std::string name = "logistics " + std::to_string(c.size.cities) + "x" +
                       std::to_string(c.size.locations_per_city) + " p" +
                       std::to_string(c.size.packages);
    for (SearchMode mode : c.modes) print(run(name, testing::logistics(c.size, 1), mode, 2));
  }
}

void examples(const std::string& dir) {
  std::printf("\n(a) the seven task sets of examples/ (21 goals), hand-written models\n");
  printHeader();
  const char* files[] = {"cover", "blocks", "pour", "handover", "storage", "tidy_home", "cook_meal"};
  RealFileSystem fs;
  for (SearchMode mode : {SearchMode::Ucs, SearchMode::Greedy}) {
    double all_search = 0, all_total = 0;
    std::size_t all_expanded = 0, goals = 0, solved = 0;
    for (const char* name : files) {
      SourceMap sources;
      DiagnosticSink diagnostics;
      CheckOptions check;
      check.import_paths = {dir + "/../stdlib"};
      CheckResult checked = Check(dir + "/" + name + ".btg", fs, sources, check, diagnostics);
      if (!checked.domain) {
        std::printf("%-34s does not check (%zu errors)\n", name, diagnostics.errorCount());
        continue;
      }
      for (std::uint32_t s = 0; s < checked.domain->task_sets.size(); ++s) {
        PlanOptions options;
        options.search.mode = mode;
        auto start = std::chrono::steady_clock::now();
        PlanResult r = Plan(*checked.domain, s, options);
        double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        Row row;
        row.name = std::string(name) + " (" + std::to_string(r.tasks.size()) + " goals)";
        row.mode = searchModeName(mode);
        row.ground_actions = r.grounding.actions;
        row.total_s = total;
        row.solved = r.allSolved();
        for (const TaskPlan& t : r.tasks) {
          row.expanded += t.stats.expanded;
          row.cost += t.cost;
          row.search_s += t.stats.seconds;
          row.search_mib = std::max(row.search_mib, t.stats.peak_bytes / 1048576.0);
          ++goals;
          solved += t.outcome == SearchOutcome::Solved;
        }
        print(row);
        all_search += row.search_s;
        all_total += total;
        all_expanded += row.expanded;
      }
    }
    std::printf("%-34s %-7s %8s %10zu %6s %10.3f %10.3f   (%zu/%zu goals solved)\n", "all",
                searchModeName(mode), "", all_expanded, "", all_search * 1e3, all_total * 1e3,
                solved, goals);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string only, examples_dir = BTGC_SOURCE_ROOT "/examples";
  double max_seconds = 30;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--max-seconds") && i + 1 < argc) max_seconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--examples") && i + 1 < argc) examples_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--no-subsumption")) g_subsumption = false;
    else if (!std::strcmp(argv[i], "--no-mutex")) g_mutexes = false;
    else {
      std::fprintf(stderr, "usage: %s [--only a|b|c|d] [--max-seconds S] [--examples DIR] [--no-subsumption] [--no-mutex]\n", argv[0]);
      return 2;
    }
  }
  if (only.empty() || only == "a") examples(examples_dir);
  if (only.empty() || only == "b") towers(max_seconds);
  if (only.empty() || only == "c") randomBlocks();
  if (only.empty() || only == "d") logisticsRows();
  std::printf("\npeak resident memory of the process: %.1f MiB\n", peakRssMiB());
  return 0;
}
