#include "compiler/plan/testing/domain_builder.h"

#include <cctype>
#include <stdexcept>

namespace btgc::plan::testing {

namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

}  // namespace

std::vector<LiteralText> parseLiterals(const std::string& text) {
  std::vector<LiteralText> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t open = text.find('(', i);
    if (open == std::string::npos) {
      if (!trim(text.substr(i)).empty()) throw std::invalid_argument("bad literals: " + text);
      break;
    }
    std::size_t close = text.find(')', open);
    if (close == std::string::npos) throw std::invalid_argument("missing ')': " + text);
    LiteralText lit;
    std::string head = trim(text.substr(i, open - i));
    if (!head.empty() && head[0] == ',') head = trim(head.substr(1));
    if (head.rfind("not ", 0) == 0) {
      lit.negated = true;
      head = trim(head.substr(4));
    }
    lit.predicate = head;
    std::string args = text.substr(open + 1, close - open - 1);
    std::size_t a = 0;
    while (!trim(args).empty() && a <= args.size()) {
      std::size_t comma = args.find(',', a);
      if (comma == std::string::npos) comma = args.size();
      lit.args.push_back(trim(args.substr(a, comma - a)));
      a = comma + 1;
      if (comma == args.size()) break;
    }
    out.push_back(std::move(lit));
    i = close + 1;
  }
  return out;
}

DomainBuilder::DomainBuilder(const std::string& name) {
  d_.name = d_.symbols.intern(name);
  model::Type object;
  object.name = d_.symbols.intern("object");
  d_.types.push_back(object);
}

model::TypeId DomainBuilder::typeId(const std::string& name) const {
  auto id = d_.findType(name);
  if (!id) throw std::invalid_argument("unknown type " + name);
  return *id;
}

model::TypeId DomainBuilder::type(const std::string& name, const std::string& parent) {
  model::Type t;
  t.name = d_.symbols.intern(name);
  t.parent = typeId(parent);
  d_.types.push_back(t);
  return static_cast<model::TypeId>(d_.types.size() - 1);
}

model::PredicateId DomainBuilder::predicate(const std::string& name, const NamedTypes& params) {
  model::Predicate p;
  p.name = d_.symbols.intern(name);
  for (const auto& [n, t] : params) {
    model::Parameter param;
    param.name = d_.symbols.intern(n);
    param.type.object_type = typeId(t);
    p.params.push_back(param);
  }
  d_.predicates.push_back(std::move(p));
  return static_cast<model::PredicateId>(d_.predicates.size() - 1);
}

model::LiteralSet DomainBuilder::schemaLiterals(const std::string& text,
                                                const model::ActionSchema& action) {
  model::LiteralSet set;
  if (trim(text) == "?") {
    set.hole = true;
    return set;
  }
  for (const LiteralText& lt : parseLiterals(text)) {
    model::Literal lit;
    auto pred = d_.findPredicate(lt.predicate);
    if (!pred) throw std::invalid_argument("unknown predicate " + lt.predicate);
    lit.predicate = *pred;
    lit.negated = lt.negated;
    for (const std::string& arg : lt.args) {
      model::Term term;
      if (arg == "_") {
        term.kind = model::Term::Kind::Wildcard;
      } else {
        term.kind = model::Term::Kind::Constant;
        term.constant = d_.symbols.intern(arg);
        for (std::size_t i = 0; i < action.params.size(); ++i)
          if (d_.nameOf(action.params[i].name) == arg) {
            term.kind = model::Term::Kind::Param;
            term.param = static_cast<std::uint32_t>(i);
          }
      }
      lit.args.push_back(term);
    }
    set.literals.push_back(std::move(lit));
  }
  return set;
}

model::ActionId DomainBuilder::action(const std::string& name, const NamedTypes& params,
                                      const std::string& pre, const std::string& add,
                                      const std::string& del, double cost) {
  model::ActionSchema a;
  a.name = d_.symbols.intern(name);
  for (const auto& [n, t] : params) {
    model::Parameter param;
    param.name = d_.symbols.intern(n);
    param.type.object_type = typeId(t);
    a.params.push_back(param);
  }
  a.pre = schemaLiterals(pre, a);
  a.add = schemaLiterals(add, a);
  a.del = schemaLiterals(del, a);
  a.cost = cost;
  d_.actions.push_back(std::move(a));
  return static_cast<model::ActionId>(d_.actions.size() - 1);
}

std::vector<model::GroundLiteral> DomainBuilder::groundLiterals(const std::string& text,
                                                                const model::TaskSet& set) {
  std::vector<model::GroundLiteral> out;
  for (const LiteralText& lt : parseLiterals(text)) {
    model::GroundLiteral lit;
    auto pred = d_.findPredicate(lt.predicate);
    if (!pred) throw std::invalid_argument("unknown predicate " + lt.predicate);
    lit.predicate = *pred;
    lit.negated = lt.negated;
    for (const std::string& arg : lt.args) {
      auto o = set.findObject(d_.symbols.find(arg));
      if (!o) throw std::invalid_argument("unknown object " + arg);
      lit.args.push_back(*o);
    }
    out.push_back(std::move(lit));
  }
  return out;
}

std::uint32_t DomainBuilder::taskSet(const std::string& name, const NamedTypes& objects,
                                     const std::string& init) {
  model::TaskSet set;
  set.name = d_.symbols.intern(name);
  for (const auto& [n, t] : objects)
    set.objects.push_back(model::Object{d_.symbols.intern(n), typeId(t), model::kNone, {}});
  set.init = groundLiterals(init, set);
  d_.task_sets.push_back(std::move(set));
  return static_cast<std::uint32_t>(d_.task_sets.size() - 1);
}

std::uint32_t DomainBuilder::task(std::uint32_t task_set, const std::string& name,
                                  const std::string& goal) {
  model::TaskSet& set = d_.task_sets.at(task_set);
  model::Task t;
  t.name = d_.symbols.intern(name);
  t.goal = groundLiterals(goal, set);
  set.tasks.push_back(std::move(t));
  return static_cast<std::uint32_t>(set.tasks.size() - 1);
}

}  // namespace btgc::plan::testing
