// PDDL export: one domain (types, constants, predicates, actions) and one problem per task.
// Requirements are declared as used: :strips :typing always; :equality (with
// :negative-preconditions) for (not (= ?x ?y)) between parameters that could name the same
// object, since btgc grounds distinct parameters with distinct objects; :negative-preconditions
// for `not` in preconditions or goals; :conditional-effects for `_` in a del list, which becomes a
// universal delete (forall (?w - type) (not ...)) as PDDL 2.1 files it; :action-costs when a
// cost is not 1. Deletes apply before adds in PDDL as in btgc, so the semantics match.
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "compiler/emit/emit.h"
#include "compiler/emit/leaf_text.h"

namespace btgc::emit {

namespace {

bool plannable(const model::ActionSchema& a) { return !a.pre.hole && !a.add.hole && !a.del.hole; }

struct Usage {
  bool negation = false, wildcard = false, costs = false, equality = false;
};

// Parameters i < j of an action whose types overlap (so the same object could fill both): btgc
// grounds distinct parameters with distinct objects, which PDDL says with (not (= ?i ?j)).
std::vector<std::pair<std::size_t, std::size_t>> overlappingParams(const model::Domain& d,
                                                                   const model::ActionSchema& a) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < a.params.size(); ++i)
    for (std::size_t j = i + 1; j < a.params.size(); ++j) {
      model::TypeId x = a.params[i].type.object_type, y = a.params[j].type.object_type;
      if (d.isSubtype(x, y) || d.isSubtype(y, x)) pairs.push_back({i, j});
    }
  return pairs;
}

Usage usageOf(const model::Domain& d) {
  Usage u;
  for (const model::ActionSchema& a : d.actions) {
    if (!plannable(a)) continue;
    for (const model::Literal& l : a.pre.literals) u.negation |= l.negated;
    for (const model::Literal& l : a.del.literals)
      for (const model::Term& t : l.args) u.wildcard |= t.kind == model::Term::Kind::Wildcard;
    u.costs |= a.cost != 1.0;
    u.equality |= !overlappingParams(d, a).empty();
  }
  for (const model::TaskSet& s : d.task_sets)
    for (const model::Task& t : s.tasks)
      for (const model::GroundLiteral& l : t.goal) u.negation |= l.negated;
  return u;
}

std::string typeName(const model::Domain& d, model::TypeId t) {
  return t < d.types.size() ? d.nameOf(d.types[t].name) : "object";
}

std::string cost(double c) {
  std::ostringstream out;
  out << c;
  return out.str();
}

class DomainWriter {
 public:
  DomainWriter(const model::Domain& d, std::ostringstream& out) : d_(d), out_(out) {}

  void literal(const model::Literal& l, const model::ActionSchema& a, bool negate,
               std::size_t& wildcards) {
    std::ostringstream atom;
    std::vector<std::string> bound;  // forall variables of this literal
    atom << "(" << d_.nameOf(d_.predicates[l.predicate].name);
    for (std::size_t i = 0; i < l.args.size(); ++i) {
      const model::Term& t = l.args[i];
      switch (t.kind) {
        case model::Term::Kind::Param: atom << " ?" << d_.nameOf(a.params[t.param].name); break;
        case model::Term::Kind::Constant: atom << " " << d_.nameOf(t.constant); break;
        case model::Term::Kind::Wildcard: {
          std::string var = "?w" + std::to_string(wildcards++);
          const auto& params = d_.predicates[l.predicate].params;
          bound.push_back(var + " - " + typeName(d_, i < params.size() ? params[i].type.object_type : 0));
          atom << " " << var;
          break;
        }
      }
    }
    atom << ")";
    std::string text = negate ? "(not " + atom.str() + ")" : atom.str();
    if (!bound.empty()) {
      out_ << " (forall (";
      for (std::size_t i = 0; i < bound.size(); ++i) out_ << (i ? " " : "") << bound[i];
      out_ << ") " << text << ")";
    } else {
      out_ << " " << text;
    }
  }

  void action(const model::ActionSchema& a, bool costs) {
    out_ << "  (:action " << d_.nameOf(a.name) << "\n    :parameters (";
    for (std::size_t i = 0; i < a.params.size(); ++i)
      out_ << (i ? " " : "") << "?" << d_.nameOf(a.params[i].name) << " - "
           << typeName(d_, a.params[i].type.object_type);
    out_ << ")\n    :precondition (and";
    std::size_t wildcards = 0;
    for (const auto& [i, j] : overlappingParams(d_, a))
      out_ << " (not (= ?" << d_.nameOf(a.params[i].name) << " ?" << d_.nameOf(a.params[j].name) << "))";
    for (const model::Literal& l : a.pre.literals) literal(l, a, l.negated, wildcards);
    out_ << ")\n    :effect (and";
    for (const model::Literal& l : a.add.literals) literal(l, a, false, wildcards);
    for (const model::Literal& l : a.del.literals) literal(l, a, true, wildcards);
    if (costs) out_ << " (increase (total-cost) " << cost(a.cost) << ")";
    out_ << "))\n";
  }

 private:
  const model::Domain& d_;
  std::ostringstream& out_;
};

std::string groundAtom(const model::Domain& d, const model::TaskSet& set,
                       const model::GroundLiteral& l) {
  std::string s = "(" + d.nameOf(d.predicates[l.predicate].name);
  for (model::ObjectIndex o : l.args) s += " " + objectName(d, set, o);
  s += ")";
  return l.negated ? "(not " + s + ")" : s;
}

}  // namespace

PddlFiles Pddl(const model::Domain& d) {
  PddlFiles files;
  Usage usage = usageOf(d);

  // Objects named inside action schemas are constants of the domain.
  std::map<std::string, model::TypeId> constants;
  for (const model::ActionSchema& a : d.actions) {
    if (!plannable(a)) continue;
    for (const model::LiteralSet* set : {&a.pre, &a.add, &a.del})
      for (const model::Literal& l : set->literals)
        for (const model::Term& t : l.args)
          if (t.kind == model::Term::Kind::Constant) constants.emplace(d.nameOf(t.constant), 0);
  }
  for (auto& [name, type] : constants)
    for (const model::TaskSet& s : d.task_sets)
      if (auto o = s.findObject(d.symbols.find(name))) {
        type = s.objects[*o].type;
        break;
      }

  std::ostringstream out;
  out << "; Generated by btgc from the domain '" << d.nameOf(d.name) << "'.\n";
  out << "(define (domain " << d.nameOf(d.name) << ")\n";
  out << "  (:requirements :strips :typing";
  if (usage.equality) out << " :equality";
  if (usage.negation || usage.equality) out << " :negative-preconditions";
  if (usage.wildcard) out << " :conditional-effects";
  if (usage.costs) out << " :action-costs";
  out << ")\n";
  out << "  (:types";
  for (std::size_t t = 1; t < d.types.size(); ++t)
    out << "\n    " << d.nameOf(d.types[t].name) << " - " << typeName(d, d.types[t].parent);
  out << ")\n";
  if (!constants.empty()) {
    out << "  (:constants";
    for (const auto& [name, type] : constants) out << "\n    " << name << " - " << typeName(d, type);
    out << ")\n";
  }
  out << "  (:predicates";
  for (const model::Predicate& p : d.predicates) {
    out << "\n    (" << d.nameOf(p.name);
    for (const model::Parameter& param : p.params)
      out << " ?" << d.nameOf(param.name) << " - " << typeName(d, param.type.object_type);
    out << ")";
  }
  out << ")\n";
  if (usage.costs) out << "  (:functions (total-cost) - number)\n";
  DomainWriter writer(d, out);
  for (const model::ActionSchema& a : d.actions) {
    if (!plannable(a)) {
      files.skipped.push_back("action '" + d.nameOf(a.name) + "' has holes (?) and is not exported");
      out << "  ; " << d.nameOf(a.name) << ": not exported, its model has holes (?)\n";
      continue;
    }
    if (usage.costs && (a.cost < 0 || std::floor(a.cost) != a.cost))
      files.skipped.push_back("action '" + d.nameOf(a.name) + "' has cost " + cost(a.cost) +
                              "; most planners accept only non-negative integer costs");
    writer.action(a, usage.costs);
  }
  out << ")\n";
  files.domain = out.str();

  for (const model::TaskSet& set : d.task_sets) {
    for (const model::Task& task : set.tasks) {
      std::string name = d.nameOf(set.name) + "-" + d.nameOf(task.name);
      std::ostringstream p;
      p << "; Generated by btgc: task '" << d.nameOf(task.name) << "' of task set '"
        << d.nameOf(set.name) << "'.\n";
      p << "(define (problem " << name << ")\n  (:domain " << d.nameOf(d.name) << ")\n";
      p << "  (:objects";
      for (const model::Object& o : set.objects)
        if (!constants.count(d.nameOf(o.name)))
          p << "\n    " << d.nameOf(o.name) << " - " << typeName(d, o.type);
      p << ")\n  (:init";
      for (const model::GroundLiteral& l : set.init)
        if (!l.negated) p << "\n    " << groundAtom(d, set, l);
      if (usage.costs) p << "\n    (= (total-cost) 0)";
      p << ")\n  (:goal (and";
      for (const model::GroundLiteral& l : task.goal) p << "\n    " << groundAtom(d, set, l);
      p << "))";
      if (usage.costs) p << "\n  (:metric minimize (total-cost))";
      p << ")\n";
      files.problems.push_back({name + ".pddl", p.str()});
    }
  }
  return files;
}

}  // namespace btgc::emit
