// Property tests of the planner against an independent brute-force planner (Dijkstra over
// explicit states) on thousands of random small problems, seeded:
//   - a BT is found iff the task is solvable (soundness and completeness, every search mode);
//   - the BT, ticked by the runtime's executor (runtime/bt) against a symbolic world built
//     straight from the random problem, reaches the goal from the initial state;
//   - the cost of a uniform-cost (and A*) plan equals the optimal plan cost.
// The brute force reads the random problem, not the planner's grounding, so grounding (static
// facts, complements, wildcards, distinct parameters) is under test too.
#include <doctest/doctest.h>

#include <functional>
#include <map>
#include <queue>
#include <random>
#include <set>

#include "compiler/plan/plan.h"
#include "compiler/plan/testing/domain_builder.h"
#include "runtime/bt/bt.h"
#include "runtime/bt/symbolic_backend.h"

using namespace btgc;
using namespace btgc::plan;

namespace {

// ---------- random problems: typed objects, predicates of arity <= 2, actions of arity <= 2

struct LiteralSpec {
  int predicate = 0;
  std::vector<int> args;  // >= 0: parameter index; -1: wildcard; <= -2: constant object -(a+2)
  bool negated = false;
};

struct ActionSpec {
  int arity = 0;
  std::vector<LiteralSpec> pre, add, del;
  double cost = 1;
};

struct ProblemSpec {
  int objects = 1;
  std::vector<int> predicate_arity;
  std::vector<ActionSpec> actions;
  std::vector<std::pair<int, std::vector<int>>> init;  // predicate, object args
  std::vector<LiteralSpec> goal;                        // args are objects
};

ProblemSpec randomProblem(std::mt19937_64& rng, bool with_arguments) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  ProblemSpec p;
  p.objects = with_arguments ? 1 + pick(3) : 1;
  int predicates = with_arguments ? 2 + pick(2) : 3 + pick(5);
  for (int i = 0; i < predicates; ++i) p.predicate_arity.push_back(with_arguments ? pick(3) : 0);
  auto literal = [&](int arity, bool allow_wildcard) {
    LiteralSpec l;
    l.predicate = pick(predicates);
    for (int k = 0; k < p.predicate_arity[l.predicate]; ++k) {
      int r = pick(10);
      if (allow_wildcard && r == 0) l.args.push_back(-1);
      else if (arity == 0 || r == 1) l.args.push_back(-2 - pick(p.objects));
      else l.args.push_back(pick(arity));
    }
    return l;
  };
  int actions = 2 + pick(with_arguments ? 4 : 7);
  for (int a = 0; a < actions; ++a) {
    ActionSpec spec;
    spec.arity = with_arguments ? pick(3) : 0;
    spec.cost = 1 + pick(3);
    int pre = pick(3), add = 1 + pick(2), del = pick(3);
    for (int i = 0; i < pre; ++i) {
      LiteralSpec l = literal(spec.arity, false);
      l.negated = pick(4) == 0;
      spec.pre.push_back(l);
    }
    for (int i = 0; i < add; ++i) spec.add.push_back(literal(spec.arity, false));
    for (int i = 0; i < del; ++i) spec.del.push_back(literal(spec.arity, true));
    p.actions.push_back(spec);
  }
  for (int pr = 0; pr < predicates; ++pr) {
    std::vector<int> args(p.predicate_arity[pr], 0);
    while (true) {
      if (pick(2) == 0) p.init.push_back({pr, args});
      std::size_t i = 0;
      while (i < args.size() && ++args[i] == p.objects) args[i++] = 0;
      if (i == args.size()) break;
    }
  }
  int goals = 1 + pick(3);
  for (int g = 0; g < goals; ++g) {
    LiteralSpec l;
    l.predicate = pick(predicates);
    for (int k = 0; k < p.predicate_arity[l.predicate]; ++k) l.args.push_back(pick(p.objects));
    l.negated = pick(5) == 0;
    p.goal.push_back(l);
  }
  return p;
}

std::string objectName(int o) { return "o" + std::to_string(o); }
std::string predicateName(int p) { return "P" + std::to_string(p); }

model::Domain toDomain(const ProblemSpec& p) {
  testing::DomainBuilder b("random");
  b.type("thing");
  for (std::size_t i = 0; i < p.predicate_arity.size(); ++i) {
    testing::NamedTypes params;
    for (int k = 0; k < p.predicate_arity[i]; ++k) params.push_back({"x" + std::to_string(k), "thing"});
    b.predicate(predicateName(static_cast<int>(i)), params);
  }
  auto text = [&](const std::vector<LiteralSpec>& lits) {
    std::string s;
    for (const LiteralSpec& l : lits) {
      if (!s.empty()) s += ", ";
      s += (l.negated ? "not " : "") + predicateName(l.predicate) + "(";
      for (std::size_t k = 0; k < l.args.size(); ++k) {
        int a = l.args[k];
        s += (k ? ", " : "") +
             (a >= 0 ? "v" + std::to_string(a) : a == -1 ? std::string("_") : objectName(-a - 2));
      }
      s += ")";
    }
    return s;
  };
  for (std::size_t i = 0; i < p.actions.size(); ++i) {
    const ActionSpec& a = p.actions[i];
    testing::NamedTypes params;
    for (int k = 0; k < a.arity; ++k) params.push_back({"v" + std::to_string(k), "thing"});
    b.action("A" + std::to_string(i), params, text(a.pre), text(a.add), text(a.del), a.cost);
  }
  testing::NamedTypes objects;
  for (int o = 0; o < p.objects; ++o) objects.push_back({objectName(o), "thing"});
  std::vector<LiteralSpec> init;
  for (const auto& [pr, args] : p.init) {
    LiteralSpec l;
    l.predicate = pr;
    for (int o : args) l.args.push_back(-2 - o);
    init.push_back(l);
  }
  std::uint32_t set = b.taskSet("T", objects, text(init));
  std::vector<LiteralSpec> goal = p.goal;
  for (LiteralSpec& l : goal)
    for (int& a : l.args) a = -2 - a;
  b.task(set, "goal", text(goal));
  return b.take();
}

// ---------- the brute force: explicit ground atoms and states, Dijkstra from the initial state

struct BruteForce {
  bt::SymbolicModel model;          // atoms and ground actions, as the executor needs them
  std::vector<double> costs;        // per ground action
  std::vector<bt::AtomId> init;
  std::vector<std::pair<bt::AtomId, bool>> goal;  // atom, must hold
  std::optional<double> optimal;    // cost of an optimal plan; nullopt when unsolvable
};

BruteForce bruteForce(const ProblemSpec& p) {
  BruteForce bf;
  auto atom = [&](int predicate, const std::vector<int>& args) {
    bt::GroundAtom a;
    a.predicate = static_cast<model::PredicateId>(predicate);
    for (int o : args) a.args.push_back(static_cast<model::ObjectIndex>(o));
    return bf.model.atoms.intern(a);
  };
  for (std::size_t pr = 0; pr < p.predicate_arity.size(); ++pr) {  // every atom, in a fixed order
    std::vector<int> args(p.predicate_arity[pr], 0);
    while (true) {
      atom(static_cast<int>(pr), args);
      std::size_t i = 0;
      while (i < args.size() && ++args[i] == p.objects) args[i++] = 0;
      if (i == args.size()) break;
    }
  }
  for (const auto& [pr, args] : p.init) bf.init.push_back(atom(pr, args));
  for (const LiteralSpec& l : p.goal) bf.goal.push_back({atom(l.predicate, l.args), !l.negated});

  for (std::size_t a = 0; a < p.actions.size(); ++a) {
    const ActionSpec& spec = p.actions[a];
    std::vector<int> binding(spec.arity, 0);
    while (true) {
      auto resolve = [&](const LiteralSpec& l, std::vector<std::vector<int>>& out) {
        // All argument vectors of the literal (wildcards range over every object).
        out = {{}};
        for (int arg : l.args) {
          std::vector<std::vector<int>> next;
          for (const auto& prefix : out) {
            if (arg == -1) {
              for (int o = 0; o < p.objects; ++o) {
                next.push_back(prefix);
                next.back().push_back(o);
              }
            } else {
              next.push_back(prefix);
              next.back().push_back(arg >= 0 ? binding[arg] : -arg - 2);
            }
          }
          out = std::move(next);
        }
      };
      bool distinct = true;  // distinct parameters take distinct objects
      for (std::size_t x = 0; x < binding.size(); ++x)
        for (std::size_t y = x + 1; y < binding.size(); ++y) distinct &= binding[x] != binding[y];
      bt::GroundActionModel g;
      g.action = static_cast<model::ActionId>(a);
      for (int o : binding) g.args.push_back(static_cast<model::ObjectIndex>(o));
      std::vector<std::vector<int>> argsets;
      for (const LiteralSpec& l : spec.pre) {
        resolve(l, argsets);
        (l.negated ? g.pre_absent : g.pre).push_back(atom(l.predicate, argsets[0]));
      }
      for (const LiteralSpec& l : spec.add) {
        resolve(l, argsets);
        g.add.push_back(atom(l.predicate, argsets[0]));
      }
      for (const LiteralSpec& l : spec.del) {
        resolve(l, argsets);
        for (const auto& args : argsets) g.del.push_back(atom(l.predicate, args));
      }
      if (distinct) {
        bf.model.actions.push_back(g);
        bf.costs.push_back(spec.cost);
      }
      std::size_t i = 0;
      while (i < binding.size() && ++binding[i] == p.objects) binding[i++] = 0;
      if (i == binding.size()) break;
    }
  }

  // Dijkstra over states (atoms <= 12 here, so a state fits a 64-bit mask).
  using State = std::uint64_t;
  auto bit = [](bt::AtomId a) { return State{1} << a; };
  State start = 0;
  for (bt::AtomId a : bf.init) start |= bit(a);
  auto isGoal = [&](State s) {
    for (const auto& [a, holds] : bf.goal)
      if (((s & bit(a)) != 0) != holds) return false;
    return true;
  };
  std::map<State, double> best;
  using Entry = std::pair<double, State>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  best[start] = 0;
  queue.push({0, start});
  while (!queue.empty()) {
    auto [c, s] = queue.top();
    queue.pop();
    if (c > best[s]) continue;
    if (isGoal(s)) {
      bf.optimal = c;
      break;
    }
    for (std::size_t a = 0; a < bf.model.actions.size(); ++a) {
      const bt::GroundActionModel& g = bf.model.actions[a];
      bool ok = true;
      for (bt::AtomId f : g.pre) ok &= (s & bit(f)) != 0;
      for (bt::AtomId f : g.pre_absent) ok &= (s & bit(f)) == 0;
      if (!ok) continue;
      State next = s;
      for (bt::AtomId f : g.del) next &= ~bit(f);
      for (bt::AtomId f : g.add) next |= bit(f);
      double nc = c + bf.costs[a];
      auto it = best.find(next);
      if (it == best.end() || nc < it->second) {
        best[next] = nc;
        queue.push({nc, next});
      }
    }
  }
  return bf;
}

// Ticks the tree with the runtime's executor from the initial state; true iff the root succeeds
// with the goal holding.
// With `reset_after_tick`, another agent puts the world back into its initial state after that
// tick: the tree must recover (the initial state satisfies one of its conditions).
bool executesToGoal(const model::BtNode& root, const BruteForce& bf,
                    std::size_t reset_after_tick = 0) {
  bt::Tree tree(root);
  bt::Disturbance disturbance;
  if (reset_after_tick > 0) {
    bt::SymbolicState init(bf.init);
    for (bt::AtomId a = 0; a < bf.model.atoms.size(); ++a)
      disturbance.script.push_back({reset_after_tick, a, init.has(a)});
  }
  bt::SymbolicBackend backend(bf.model, bt::SymbolicState(bf.init), {}, disturbance);
  bt::RunOptions options;
  options.max_time = 1000;
  bt::RunResult run = bt::run(tree, backend, options);
  if (run.status != bt::NodeStatus::Success) return false;
  for (const auto& [a, holds] : bf.goal)
    if (backend.state().has(a) != holds) return false;
  return true;
}

double planCost(const TaskPlan& plan, const model::Domain& d) {
  double cost = 0;
  for (const ActionInstance& a : plan.plan) cost += d.actions[a.action].cost;
  return cost;
}

void checkProblems(std::uint64_t seed, int count, bool with_arguments) {
  std::mt19937_64 rng(seed);
  int solvable = 0;
  for (int i = 0; i < count; ++i) {
    ProblemSpec spec = randomProblem(rng, with_arguments);
    model::Domain d = toDomain(spec);
    BruteForce bf = bruteForce(spec);
    CAPTURE(seed);
    CAPTURE(i);
    solvable += bf.optimal.has_value();
    for (SearchMode mode :
         {SearchMode::Ucs, SearchMode::AStar, SearchMode::Greedy, SearchMode::Weighted}) {
      CAPTURE(searchModeName(mode));
      PlanOptions options;
      options.search.mode = mode;
      options.tree.scope = mode == SearchMode::Ucs ? TreeScope::Explored : TreeScope::Path;
      PlanResult r = Plan(d, 0, options);
      REQUIRE(r.tasks.size() == 1);
      const TaskPlan& t = r.tasks[0];
      REQUIRE((t.outcome == SearchOutcome::Solved) == bf.optimal.has_value());
      if (!bf.optimal) {
        CHECK(t.context.has_value());
        continue;
      }
      REQUIRE(t.tree.has_value());
      CHECK(planCost(t, d) == doctest::Approx(t.cost));
      bool optimal = mode == SearchMode::Ucs || mode == SearchMode::AStar;
      if (optimal) CHECK(t.cost == doctest::Approx(*bf.optimal));
      else CHECK(t.cost >= *bf.optimal - 1e-9);
      CHECK(executesToGoal(t.tree->root, bf));
      CHECK(executesToGoal(t.tree->root, bf, 1 + rng() % 5));
    }
  }
  // The generator must produce both kinds, or the test proves little.
  CHECK(solvable > count / 5);
  CHECK(solvable < count);
}

}  // namespace

TEST_CASE("random propositional problems: sound, complete, optimal, and the BT executes") {
  checkProblems(20240601, 2500, false);
}

TEST_CASE("random problems with typed arguments, constants and wildcards") {
  checkProblems(7, 2500, true);
}
