// Planner benchmark (bench/plan/run.sh): expansions, time, expansions per second and memory for
//  (a) the 21 goals of the seven example task sets (examples/*.btg, through the front end);
//  (b) blocks-world towers n = 3..14, 4-operator and 2-operator models, UCS and greedy;
//  (c) random blocks-world instances n = 6, 8, 10 (fixed seeds);
//  (d) a logistics domain with thousands of ground actions.
// A row runs the pipeline of plan::Plan for one task set — grounding, analysis, one search per
// goal, the tree of each solved goal — and times each phase in CPU time of this thread, so that
// other processes on a shared machine disturb the numbers less than wall time would. Towers,
// random instances and logistics build the tree in path scope (so that the size of an exhaustive
// explored tree does not dominate the search being measured); the examples build the default
// explored tree, which is what `btgc plan --all` pays.
//
// --baseline also runs the previous search (bench/plan/baseline/, frozen) on the same grounding in
// the same process, prints its time next to the current one, and checks that
// both searches expanded the same conditions in the same order with the same counts ("same").
//
//   btgc_bench_plan [--only a|b|c|d] [--max-seconds S] [--examples DIR] [--baseline]
//                   [--repeat N] [--filter TEXT] [--no-subsumption] [--no-mutex]
// --repeat N: short rows run up to N times (default 5) and keep the fastest; 1 gives the cold
// numbers of a fresh process.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "bench/plan/baseline/baseline.h"
#include "compiler/base/file_system.h"
#include "compiler/base/source.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/plan/plan.h"
#include "compiler/plan/testing/benchmark_domains.h"

using namespace btgc;
using namespace btgc::plan;

namespace {

struct Flags {
  bool subsumption = true;  // --no-subsumption: what each pruning is worth
  bool mutexes = true;      // --no-mutex
  bool baseline = false;
  std::string filter;       // only rows whose problem name contains it
  double max_seconds = 30;
  int repeat = 5;           // runs of a short row (the fastest is kept); 1: cold numbers
} g_flags;

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
}

enum class Engine { Current, Baseline };

// One task set planned by one engine.
struct Measured {
  std::size_t ground_actions = 0, goals = 0, solved = 0, expanded = 0;
  double cost = 0;
  double prepare_s = 0;  // grounding, analysis, planner tables
  double search_s = 0, tree_s = 0;
  double search_mib = 0;
  std::vector<SearchResult> searches;  // kept for the comparison of the two engines
  double total() const { return prepare_s + search_s + tree_s; }
};

Measured measure(const model::Domain& d, std::uint32_t set, SearchMode mode, TreeScope scope,
                 std::size_t max_expansions, Engine engine) {
  SearchOptions search;
  search.mode = mode;
  search.subsumption = g_flags.subsumption;
  search.max_expansions = max_expansions;
  AnalysisOptions analysis_options;
  analysis_options.h2_mutexes = g_flags.mutexes;
  TreeOptions tree;
  tree.scope = scope;

  Measured m;
  double t0 = cpuSeconds();
  GroundingResult grounding = Ground(d, set);
  TaskAnalysis analysis = Analyze(grounding.task, analysis_options);
  std::optional<RegressionPlanner> current;
  std::optional<baseline::RegressionPlanner> previous;
  if (engine == Engine::Current) current.emplace(grounding.task, analysis);
  else previous.emplace(grounding.task, analysis);
  m.prepare_s = cpuSeconds() - t0;
  m.ground_actions = grounding.task.actions.size();
  for (const Goal& goal : grounding.task.goals) {
    double s0 = cpuSeconds();
    SearchResult r = current ? current->search(goal, search) : previous->search(goal, search);
    double s1 = cpuSeconds();
    if (r.outcome == SearchOutcome::Solved) {
      model::BtNode root = BuildTree(grounding.task, r, tree);  // one tree builder for both
      ++m.solved;
      m.cost += r.cost;
    }
    m.tree_s += cpuSeconds() - s1;
    m.search_s += s1 - s0;
    ++m.goals;
    m.expanded += r.stats.expanded;
    m.search_mib = std::max(m.search_mib, static_cast<double>(r.stats.peak_bytes) / 1048576.0);
    m.searches.push_back(std::move(r));
  }
  return m;
}

// Whether two engines' searches are the same: outcome, cost, plan, counts, expansion order.
bool sameSearches(const Measured& a, const Measured& b) {
  if (a.searches.size() != b.searches.size()) return false;
  for (std::size_t i = 0; i < a.searches.size(); ++i) {
    const SearchResult& x = a.searches[i];
    const SearchResult& y = b.searches[i];
    if (x.outcome != y.outcome || x.cost != y.cost || x.plan != y.plan ||
        x.expanded != y.expanded || x.closest != y.closest ||
        x.stats.generated != y.stats.generated || x.stats.pruned_mutex != y.stats.pruned_mutex ||
        x.stats.pruned_duplicate != y.stats.pruned_duplicate ||
        x.stats.pruned_subsumed != y.stats.pruned_subsumed)
      return false;
  }
  return true;
}

void printHeader() {
  std::printf("%-30s %-7s %7s %9s %5s %10s %10s %10s %8s", "problem", "search", "actions",
              "expanded", "cost", "search ms", "total ms", "exp/s", "mem MiB");
  if (g_flags.baseline)
    std::printf(" %11s %10s %10s %7s %5s", "base search", "base total", "base exp/s", "speedup",
                "same");
  std::printf("\n");
  std::fflush(stdout);
}

void printRow(const std::string& name, SearchMode mode, const Measured& m, const Measured* base) {
  auto rate = [](const Measured& x) { return x.search_s > 0 ? x.expanded / x.search_s : 0.0; };
  char cost[16];
  if (m.solved == m.goals) std::snprintf(cost, sizeof cost, "%g", m.cost);
  else std::snprintf(cost, sizeof cost, "-");
  std::printf("%-30s %-7s %7zu %9zu %5s %10.3f %10.3f %10.0f %8.1f", name.c_str(),
              searchModeName(mode), m.ground_actions, m.expanded, cost, m.search_s * 1e3,
              m.total() * 1e3, rate(m), m.search_mib);
  if (base)
    std::printf(" %11.3f %10.3f %10.0f %6.2fx %5s", base->search_s * 1e3, base->total() * 1e3,
                rate(*base), m.search_s > 0 ? base->search_s / m.search_s : 0.0,
                sameSearches(m, *base) ? "yes" : "NO");
  std::printf("\n");
  std::fflush(stdout);
}

struct Totals {
  std::size_t expanded = 0, goals = 0, solved = 0;
  double search_s = 0, total_s = 0, base_search_s = 0, base_total_s = 0, mib = 0;
  double prepare_s = 0, tree_s = 0;
};

// Measures, prints and returns one row (the current engine's measurement).
Measured row(const std::string& name, const model::Domain& d, std::uint32_t set, SearchMode mode,
             TreeScope scope, std::size_t max_expansions, Totals* totals = nullptr) {
  // Short rows run several times, alternating engines, and keep each engine's fastest run: the
  // first run of a row is cold (caches, fresh pages), and a shared machine adds noise.
  Measured m, base;
  for (int run = 0; run < g_flags.repeat; ++run) {
    Measured now = measure(d, set, mode, scope, max_expansions, Engine::Current);
    if (run == 0 || now.total() < m.total()) m = std::move(now);
    if (g_flags.baseline) {
      Measured then = measure(d, set, mode, scope, max_expansions, Engine::Baseline);
      if (run == 0 || then.total() < base.total()) base = std::move(then);
    }
    if (m.total() + base.total() > 0.05) break;
  }
  printRow(name, mode, m, g_flags.baseline ? &base : nullptr);
  if (totals) {
    totals->expanded += m.expanded;
    totals->goals += m.goals;
    totals->solved += m.solved;
    totals->search_s += m.search_s;
    totals->total_s += m.total();
    totals->prepare_s += m.prepare_s;
    totals->tree_s += m.tree_s;
    totals->base_search_s += base.search_s;
    totals->base_total_s += base.total();
    totals->mib = std::max(totals->mib, m.search_mib);
  }
  return m;
}

bool selected(const std::string& name) {
  return g_flags.filter.empty() || name.find(g_flags.filter) != std::string::npos;
}

// An expansion cap derived from a time budget (500k expansions per second, the caps of the
// earlier benchmark runs); a row that hits it shows "-" as its cost.
std::size_t capFor(double seconds) { return static_cast<std::size_t>(seconds * 5e5); }

void examples(const std::string& dir) {
  std::printf("\n(a) the seven task sets of examples/ (21 goals), hand-written models, explored trees\n");
  printHeader();
  const char* files[] = {"cover", "blocks", "pour", "handover", "storage", "tidy_home", "cook_meal"};
  RealFileSystem fs;
  std::vector<std::pair<std::string, model::Domain>> domains;
  for (const char* name : files) {
    SourceMap sources;
    DiagnosticSink diagnostics;
    CheckOptions check;
    check.import_paths = {dir + "/../stdlib"};
    CheckResult checked = Check(dir + "/" + name + ".btg", fs, sources, check, diagnostics);
    if (!checked.domain) {
      std::printf("%-30s does not check (%zu errors)\n", name, diagnostics.errorCount());
      continue;
    }
    domains.emplace_back(name, *checked.domain);
  }
  for (SearchMode mode : {SearchMode::Ucs, SearchMode::Greedy}) {
    Totals all;
    for (const auto& [name, domain] : domains)
      for (std::uint32_t s = 0; s < domain.task_sets.size(); ++s)
        row(name + " (" + std::to_string(domain.task_sets[s].tasks.size()) + " goals)", domain, s,
            mode, TreeScope::Explored, 0, &all);
    std::printf("%-30s %-7s %7s %9zu %5s %10.3f %10.3f %10s %8.1f", "all", searchModeName(mode),
                "", all.expanded, "", all.search_s * 1e3, all.total_s * 1e3, "", all.mib);
    if (g_flags.baseline)
      std::printf(" %11.3f %10.3f %10s %6.2fx", all.base_search_s * 1e3, all.base_total_s * 1e3,
                  "", all.total_s > 0 ? all.base_total_s / all.total_s : 0.0);
    std::printf("   (%zu/%zu goals solved)\n", all.solved, all.goals);
    std::printf("%-30s %-7s grounding and analysis %.3f ms, search %.3f ms, trees %.3f ms\n", "",
                "", all.prepare_s * 1e3, all.search_s * 1e3, all.tree_s * 1e3);
  }
}

void towers() {
  std::printf("\n(b) blocks-world towers\n");
  printHeader();
  for (SearchMode mode : {SearchMode::Ucs, SearchMode::Greedy}) {
    for (int ops : {4, 2}) {
      for (int n = 3; n <= 14; ++n) {
        std::string name = std::to_string(ops) + "-op tower " + std::to_string(n);
        if (!selected(name)) continue;
        model::Domain d = ops == 4 ? testing::blocksFourOpTower(n) : testing::blocksTwoOpTower(n);
        Measured m = row(name, d, 0, mode, TreeScope::Path, capFor(g_flags.max_seconds));
        if (m.solved < m.goals || m.total() > g_flags.max_seconds) break;  // the next is harder
      }
    }
  }
}

void randomBlocks() {
  std::printf("\n(c) random blocks world (4-op), seeds 1..3\n");
  printHeader();
  for (int n : {6, 8, 10})
    for (std::uint64_t seed = 1; seed <= 3; ++seed)
      for (SearchMode mode : {SearchMode::Ucs, SearchMode::AStar, SearchMode::Greedy}) {
        std::string name = "random n=" + std::to_string(n) + " seed " + std::to_string(seed);
        if (selected(name))
          row(name, testing::blocksRandom(n, seed), 0, mode, TreeScope::Path, capFor(2));
      }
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
    if (!selected(name)) continue;
    for (SearchMode mode : c.modes)
      row(name, testing::logistics(c.size, 1), 0, mode, TreeScope::Path, capFor(2));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string only, examples_dir = BTGC_SOURCE_ROOT "/examples";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--max-seconds") && i + 1 < argc) g_flags.max_seconds = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--examples") && i + 1 < argc) examples_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) g_flags.filter = argv[++i];
    else if (!std::strcmp(argv[i], "--baseline")) g_flags.baseline = true;
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) g_flags.repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--no-subsumption")) g_flags.subsumption = false;
    else if (!std::strcmp(argv[i], "--no-mutex")) g_flags.mutexes = false;
    else {
      std::fprintf(stderr,
                   "usage: %s [--only a|b|c|d] [--max-seconds S] [--examples DIR] [--baseline]\n"
                   "          [--repeat N] [--filter TEXT] [--no-subsumption] [--no-mutex]\n",
                   argv[0]);
      return 2;
    }
  }
  std::printf("times are CPU milliseconds of the planning thread%s\n",
              g_flags.baseline ? "; base = the previous search (bench/plan/baseline)" : "");
  if (only.empty() || only == "a") examples(examples_dir);
  if (only.empty() || only == "b") towers();
  if (only.empty() || only == "c") randomBlocks();
  if (only.empty() || only == "d") logisticsRows();
  std::printf("\npeak resident memory of the process: %.1f MiB\n", peakRssMiB());
  return 0;
}
