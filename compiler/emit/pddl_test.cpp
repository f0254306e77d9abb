#include <doctest/doctest.h>

#include <functional>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"
#include "compiler/plan/testing/benchmark_domains.h"

using namespace btgc;

namespace {

// ---- An independent reading of the exported PDDL: S-expressions, typed grounding and Dijkstra.
// If it finds the same optimal costs as the planner on the .btg model, the export means the same.

struct Sexp {
  std::string atom;  // empty for a list
  std::vector<Sexp> list;
  bool isAtom() const { return !atom.empty(); }
};

Sexp parseSexp(const std::string& text) {
  std::vector<std::string> tokens;
  for (std::size_t i = 0; i < text.size();) {
    char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(' || c == ')') {
      tokens.push_back(std::string(1, c));
      ++i;
    } else {
      std::size_t b = i;
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '(' &&
             text[i] != ')')
        ++i;
      tokens.push_back(text.substr(b, i - b));
    }
  }
  std::size_t at = 0;
  std::function<Sexp()> read = [&]() {
    if (at >= tokens.size()) throw std::runtime_error("unexpected end");
    Sexp s;
    if (tokens[at] != "(") {
      if (tokens[at] == ")") throw std::runtime_error("unbalanced ')'");
      s.atom = tokens[at++];
      return s;
    }
    ++at;
    while (at < tokens.size() && tokens[at] != ")") s.list.push_back(read());
    if (at >= tokens.size()) throw std::runtime_error("unbalanced '('");
    ++at;
    return s;
  };
  Sexp s = read();
  if (at != tokens.size()) throw std::runtime_error("trailing tokens");
  return s;
}

// "a b - t c - u" -> {(a, t), (b, t), (c, u)}
std::vector<std::pair<std::string, std::string>> typedList(const std::vector<Sexp>& items, std::size_t from) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> pending;
  for (std::size_t i = from; i < items.size(); ++i) {
    if (items[i].atom == "-") {
      for (const std::string& p : pending) out.push_back({p, items[i + 1].atom});
      pending.clear();
      ++i;
    } else {
      pending.push_back(items[i].atom);
    }
  }
  for (const std::string& p : pending) out.push_back({p, "object"});
  return out;
}

const Sexp* section(const Sexp& root, const std::string& key) {
  for (const Sexp& s : root.list)
    if (!s.list.empty() && s.list[0].atom == key) return &s;
  return nullptr;
}

std::optional<double> optimalCost(const std::string& domain_text, const std::string& problem_text) {
  Sexp domain = parseSexp(domain_text), problem = parseSexp(problem_text);
  std::map<std::string, std::string> parent;
  if (const Sexp* types = section(domain, ":types"))
    for (const auto& [t, p] : typedList(types->list, 1)) parent[t] = p;
  std::vector<std::pair<std::string, std::string>> objects;
  if (const Sexp* c = section(domain, ":constants")) objects = typedList(c->list, 1);
  for (const auto& o : typedList(section(problem, ":objects")->list, 1)) objects.push_back(o);
  auto isA = [&](std::string t, const std::string& want) {
    for (int k = 0; k < 32; ++k) {
      if (t == want) return true;
      if (!parent.count(t)) return want == "object";
      t = parent[t];
    }
    return false;
  };
  using State = std::set<std::string>;
  auto atomText = [&](const Sexp& a, const std::map<std::string, std::string>& b) {
    std::string s = a.list[0].atom;
    for (std::size_t i = 1; i < a.list.size(); ++i) {
      const std::string& x = a.list[i].atom;
      s += " " + (x[0] == '?' ? b.at(x) : x);
    }
    return s;
  };
  struct Ground {
    std::vector<std::string> pos, neg, add, del;
    double cost = 1;
  };
  std::vector<Ground> actions;
  for (const Sexp& s : domain.list) {
    if (s.list.empty() || s.list[0].atom != ":action") continue;
    std::map<std::string, const Sexp*> parts;
    for (std::size_t i = 2; i + 1 < s.list.size(); i += 2) parts[s.list[i].atom] = &s.list[i + 1];
    auto params = typedList(parts[":parameters"]->list, 0);
    std::map<std::string, std::string> binding;
    std::function<void(std::size_t)> bind = [&](std::size_t k) {
      if (k < params.size()) {
        for (const auto& [o, t] : objects)
          if (isA(t, params[k].second)) {
            binding[params[k].first] = o;
            bind(k + 1);
          }
        return;
      }
      Ground g;
      for (std::size_t i = 1; i < parts[":precondition"]->list.size(); ++i) {
        const Sexp& l = parts[":precondition"]->list[i];
        if (l.list[0].atom == "not" && l.list[1].list[0].atom == "=") {  // (not (= ?a ?b))
          if (binding.at(l.list[1].list[1].atom) == binding.at(l.list[1].list[2].atom)) return;
          continue;
        }
        if (l.list[0].atom == "not") g.neg.push_back(atomText(l.list[1], binding));
        else g.pos.push_back(atomText(l, binding));
      }
      for (std::size_t i = 1; i < parts[":effect"]->list.size(); ++i) {
        const Sexp& e = parts[":effect"]->list[i];
        const std::string& head = e.list[0].atom;
        if (head == "increase") g.cost = std::stod(e.list[2].atom);
        else if (head == "not") g.del.push_back(atomText(e.list[1], binding));
        else if (head == "forall") {
          auto vars = typedList(e.list[1].list, 0);
          REQUIRE(vars.size() == 1);
          for (const auto& [o, t] : objects)
            if (isA(t, vars[0].second)) {
              binding[vars[0].first] = o;
              g.del.push_back(atomText(e.list[2].list[1], binding));
            }
        } else g.add.push_back(atomText(e, binding));
      }
      actions.push_back(g);
    };
    bind(0);
  }
  State init;
  for (std::size_t i = 1; i < section(problem, ":init")->list.size(); ++i) {
    const Sexp& a = section(problem, ":init")->list[i];
    if (a.list[0].atom != "=") init.insert(atomText(a, {}));
  }
  const Sexp& goal = section(problem, ":goal")->list[1];
  auto satisfied = [&](const State& s) {
    for (std::size_t i = 1; i < goal.list.size(); ++i) {
      const Sexp& l = goal.list[i];
      bool negated = l.list[0].atom == "not";
      if (s.count(atomText(negated ? l.list[1] : l, {})) == negated) return false;
    }
    return true;
  };
  std::map<State, double> best{{init, 0}};
  using Entry = std::pair<double, State>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.push({0, init});
  while (!queue.empty()) {
    auto [c, s] = queue.top();
    queue.pop();
    if (c > best[s]) continue;
    if (satisfied(s)) return c;
    for (const Ground& g : actions) {
      bool ok = true;
      for (const auto& p : g.pos) ok &= s.count(p) > 0;
      for (const auto& n : g.neg) ok &= s.count(n) == 0;
      if (!ok) continue;
      State next = s;
      for (const auto& d : g.del) next.erase(d);
      for (const auto& a : g.add) next.insert(a);
      auto it = best.find(next);
      if (it == best.end() || c + g.cost < it->second) {
        best[next] = c + g.cost;
        queue.push({c + g.cost, next});
      }
    }
  }
  return std::nullopt;
}

void checkSameOptimalCosts(const model::Domain& d) {
  emit::PddlFiles files = emit::Pddl(d);
  std::size_t problem = 0;
  for (std::uint32_t s = 0; s < d.task_sets.size(); ++s) {
    plan::PlanResult r = plan::Plan(d, s, {});
    for (const plan::TaskPlan& t : r.tasks) {
      INFO(files.problems[problem].first);
      std::optional<double> pddl = optimalCost(files.domain, files.problems[problem++].second);
      REQUIRE(pddl.has_value() == (t.outcome == plan::SearchOutcome::Solved));
      if (pddl) CHECK(*pddl == t.cost);
    }
  }
}

}  // namespace

TEST_CASE("the exported PDDL has the same optimal plans as the model") {
  checkSameOptimalCosts(emit::testing::stackDomain());
  checkSameOptimalCosts(plan::testing::blocksFourOpTower(3));
  checkSameOptimalCosts(plan::testing::blocksTwoOpTower(3));
}

TEST_CASE("requirements are declared as the domain uses them") {
  std::string plain = emit::Pddl(plan::testing::blocksFourOpTower(3)).domain;
  CHECK(plain.find("(:requirements :strips :typing :equality :negative-preconditions)") !=
        std::string::npos);
  CHECK(plain.find(":precondition (and (not (= ?x ?y)) (Holding ?x) (Clear ?y))") != std::string::npos);
  CHECK(plain.find("total-cost") == std::string::npos);
  emit::PddlFiles rich = emit::Pddl(emit::testing::stackDomain());
  CHECK(rich.domain.find("(:requirements :strips :typing :equality :negative-preconditions "
                         ":conditional-effects :action-costs)") != std::string::npos);
  CHECK(rich.domain.find("(forall (?w0 - surface) (not (On ?x ?w0)))") != std::string::npos);
  CHECK(rich.domain.find("(increase (total-cost) 2)") != std::string::npos);
  REQUIRE(rich.problems.size() == 2);
  CHECK(rich.problems[0].first == "Stacks-stack.pddl");
  CHECK(rich.problems[1].second.find("(:metric minimize (total-cost))") != std::string::npos);
  CHECK(rich.problems[1].second.find("(not (Broken b))") != std::string::npos);
}

TEST_CASE("actions with holes are left out and listed") {
  emit::PddlFiles files = emit::Pddl(emit::testing::stackDomain());
  CHECK(files.domain.find("(:action Push") == std::string::npos);
  CHECK(files.domain.find("; Push: not exported") != std::string::npos);
  REQUIRE(files.skipped.size() == 1);
  CHECK(files.skipped[0] == "action 'Push' has holes (?) and is not exported");
}

TEST_CASE("objects named in actions become constants of the domain") {
  plan::testing::DomainBuilder b("shelf");
  b.type("block");
  b.type("place");
  b.predicate("On", {{"x", "block"}, {"p", "place"}});
  b.action("ToShelf", {{"x", "block"}}, "On(x, floor)", "On(x, shelf)", "On(x, floor)");
  b.taskSet("T", {{"a", "block"}, {"floor", "place"}, {"shelf", "place"}}, "On(a, floor)");
  b.task(0, "up", "On(a, shelf)");
  model::Domain d = b.take();
  emit::PddlFiles files = emit::Pddl(d);
  CHECK(files.domain.find("(:constants\n    floor - place\n    shelf - place)") != std::string::npos);
  CHECK(files.problems[0].second.find("(:objects\n    a - block)") != std::string::npos);
  checkSameOptimalCosts(d);
}
