#include "compiler/ground/schema.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <tuple>

namespace btgc::ground {

using model::kNone;
using model::Literal;
using model::ObjectIndex;
using model::Term;

namespace {

auto termKey(const Term& t) {
  return std::make_tuple(static_cast<int>(t.kind), t.kind == Term::Kind::Param ? t.param : 0u,
                         t.kind == Term::Kind::Constant ? t.constant.id : 0u);
}

}  // namespace

bool sameLiteral(const Literal& a, const Literal& b) {
  if (a.predicate != b.predicate || a.negated != b.negated || a.args.size() != b.args.size())
    return false;
  for (std::size_t i = 0; i < a.args.size(); ++i)
    if (termKey(a.args[i]) != termKey(b.args[i])) return false;
  return true;
}

bool literalLess(const Literal& a, const Literal& b) {
  if (a.predicate != b.predicate) return a.predicate < b.predicate;
  if (a.negated != b.negated) return a.negated < b.negated;
  for (std::size_t i = 0; i < std::min(a.args.size(), b.args.size()); ++i)
    if (termKey(a.args[i]) != termKey(b.args[i])) return termKey(a.args[i]) < termKey(b.args[i]);
  return a.args.size() < b.args.size();
}

bool contains(const std::vector<Literal>& list, const Literal& lit) {
  return std::any_of(list.begin(), list.end(), [&](const Literal& l) { return sameLiteral(l, lit); });
}

bool requiresOwnEffect(const ActionModel& model, const Literal& pre) {
  Literal effect = pre;
  effect.negated = false;
  return contains(pre.negated ? model.del : model.add, effect);
}

bool widensDelete(const std::vector<Literal>& del, const Literal& p) {
  for (const Literal& d : del) {
    if (d.predicate != p.predicate || d.negated != p.negated || d.args.size() != p.args.size())
      continue;
    bool widens = true;
    for (std::size_t i = 0; i < p.args.size() && widens; ++i)
      widens = p.args[i].kind == Term::Kind::Wildcard
                   ? d.args[i].kind == Term::Kind::Param
                   : p.args[i].kind == d.args[i].kind && p.args[i].param == d.args[i].param &&
                         p.args[i].constant == d.args[i].constant;
    if (widens) return true;
  }
  return false;
}

void erase(std::vector<Literal>& list, const Literal& lit) {
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const Literal& l) { return sameLiteral(l, lit); }),
             list.end());
}

std::size_t wildcardCount(const Literal& lit) {
  return static_cast<std::size_t>(
      std::count_if(lit.args.begin(), lit.args.end(),
                    [](const model::Term& t) { return t.kind == model::Term::Kind::Wildcard; }));
}

bool ActionModel::operator==(const ActionModel& o) const {
  auto same = [](const std::vector<Literal>& a, const std::vector<Literal>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!sameLiteral(a[i], b[i])) return false;
    return true;
  };
  return same(pre, o.pre) && same(add, o.add) && same(del, o.del);
}

void canonicalize(ActionModel& model) {
  for (std::vector<Literal>* clause : {&model.pre, &model.add, &model.del}) {
    for (Literal& l : *clause) l.span = {};
    std::sort(clause->begin(), clause->end(), literalLess);
    clause->erase(std::unique(clause->begin(), clause->end(), sameLiteral), clause->end());
  }
  std::vector<Literal> del;
  for (const Literal& l : model.del)
    if (!contains(model.add, l)) del.push_back(l);
  model.del = std::move(del);
}

ActionModel Schema::given() const {
  ActionModel m;
  if (!decl.pre.hole) m.pre = decl.pre.literals;
  if (!decl.add.hole) m.add = decl.add.literals;
  if (!decl.del.hole) m.del = decl.del.literals;
  canonicalize(m);
  return m;
}

namespace {

std::string camelCase(const std::string& snake) {
  std::string out;
  bool upper = true;
  for (char c : snake) {
    if (c == '_') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

bool bindableSomewhere(const model::Domain& d, const model::PolicyTemplate& policy) {
  for (const model::TaskSet& set : d.task_sets) {
    bool ok = true;
    for (const model::Parameter& p : policy.params)
      ok = ok && p.type.is_object && !d.objectsOfType(set, p.type.object_type).empty();
    if (ok) return true;
  }
  return false;
}

}  // namespace

namespace {

// Whether a top-level declaration already has the name (one namespace: types, predicates,
// senses, policies, actions, scenes, task sets), or a schema derived before.
bool nameTaken(const model::Domain& domain, const std::string& name,
               const std::vector<Schema>& derived) {
  if (domain.findPredicate(name) || domain.findPolicy(name) || domain.findType(name) ||
      domain.findAction(name) || domain.findTaskSet(name))
    return true;
  for (const model::Scene& scene : domain.scenes)
    if (domain.nameOf(scene.name) == name) return true;
  for (const model::Sense& sense : domain.senses)
    if (domain.nameOf(sense.name) == name) return true;
  for (const Schema& s : derived)
    if (domain.nameOf(s.decl.name) == name) return true;
  return false;
}

}  // namespace

std::vector<Schema> schemasOf(model::Domain& domain) {
  std::vector<Schema> out;
  for (model::ActionId a = 0; a < domain.actions.size(); ++a) {
    Schema s;
    s.decl = domain.actions[a];
    s.source = a;
    out.push_back(std::move(s));
  }
  if (!out.empty()) return out;
  // No action models at all: one schema per policy template. Its name is the template's in
  // CamelCase, made unique against the other declarations.
  for (model::PolicyId p = 0; p < domain.policies.size(); ++p) {
    const model::PolicyTemplate& policy = domain.policies[p];
    if (!bindableSomewhere(domain, policy)) continue;
    Schema s;
    s.derived = true;
    std::string name = camelCase(domain.nameOf(policy.name));
    while (nameTaken(domain, name, out)) name += "Action";
    s.decl.name = domain.symbols.intern(name);
    s.decl.params = policy.params;
    s.decl.pre.hole = s.decl.add.hole = s.decl.del.hole = true;
    s.decl.policies = {p};
    s.decl.span = policy.span;
    out.push_back(std::move(s));
  }
  return out;
}

std::string literalText(const model::Domain& domain, const model::ActionSchema& schema,
                        const Literal& literal) {
  return domain.toString(literal, schema);
}

std::string modelText(const model::Domain& domain, const model::ActionSchema& schema,
                      const ActionModel& model) {
  auto clause = [&](const char* name, const std::vector<Literal>& lits) {
    std::string out = std::string(name) + ":";
    for (std::size_t i = 0; i < lits.size(); ++i)
      out += (i ? ", " : " ") + literalText(domain, schema, lits[i]);
    return out;
  };
  return clause("pre", model.pre) + "; " + clause("add", model.add) + "; " +
         clause("del", model.del);
}

std::string bindingText(const model::Domain& domain, const model::TaskSet& set,
                        const model::ActionSchema& schema,
                        const std::vector<ObjectIndex>& binding) {
  std::string out = (schema.name.valid() ? domain.nameOf(schema.name) : std::string("?")) + "(";
  for (std::size_t i = 0; i < binding.size(); ++i)
    out += (i ? ", " : "") + (binding[i] < set.objects.size()
                                  ? domain.nameOf(set.objects[binding[i]].name)
                                  : std::string("?"));
  return out + ")";
}

namespace {

ObjectIndex resolve(const Term& t, const std::vector<ObjectIndex>& binding,
                    const model::Domain& domain, const model::TaskSet& set) {
  switch (t.kind) {
    case Term::Kind::Param:
      return t.param < binding.size() ? binding[t.param] : kNone;
    case Term::Kind::Constant:
      return set.findObject(t.constant).value_or(kNone);
    case Term::Kind::Wildcard:
      return kNone;
  }
  return kNone;
}

}  // namespace

std::optional<Atom> groundLiteral(const Literal& literal, const std::vector<ObjectIndex>& binding,
                                  const model::Domain& domain, const model::TaskSet& set) {
  Atom atom{literal.predicate, {}};
  for (const Term& t : literal.args) {
    ObjectIndex o = resolve(t, binding, domain, set);
    if (o == kNone) return std::nullopt;
    atom.args.push_back(o);
  }
  return atom;
}

bool matches(const Literal& literal, const Atom& atom, const std::vector<ObjectIndex>& binding,
             const model::Domain& domain, const model::TaskSet& set) {
  if (literal.predicate != atom.predicate || literal.args.size() != atom.args.size()) return false;
  for (std::size_t i = 0; i < literal.args.size(); ++i) {
    if (literal.args[i].kind == Term::Kind::Wildcard) continue;
    if (resolve(literal.args[i], binding, domain, set) != atom.args[i]) return false;
  }
  return true;
}

std::optional<Literal> liftAtom(const Atom& atom, const std::vector<ObjectIndex>& binding,
                                const model::Domain& domain, const model::ActionSchema& schema) {
  const model::Predicate& pred = domain.predicates.at(atom.predicate);
  Literal lit;
  lit.predicate = atom.predicate;
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    auto it = std::find(binding.begin(), binding.end(), atom.args[i]);
    if (it == binding.end()) return std::nullopt;
    auto param = static_cast<std::uint32_t>(it - binding.begin());
    if (!domain.isSubtype(schema.params[param].type.object_type, pred.params[i].type.object_type))
      return std::nullopt;
    lit.args.push_back(Term{Term::Kind::Param, param, {}});
  }
  return lit;
}

std::vector<std::vector<ObjectIndex>> bindings(const model::Domain& domain,
                                               const model::TaskSet& set,
                                               const model::ActionSchema& schema) {
  std::vector<std::vector<ObjectIndex>> out;
  std::vector<ObjectIndex> current;
  std::vector<std::vector<ObjectIndex>> choices;
  for (const model::Parameter& p : schema.params) {
    if (!p.type.is_object) return {};
    choices.push_back(domain.objectsOfType(set, p.type.object_type));
  }
  // Depth-first over the parameters, objects distinct.
  std::function<void()> descend = [&] {
    if (current.size() == choices.size()) {
      out.push_back(current);
      return;
    }
    for (ObjectIndex o : choices[current.size()]) {
      if (std::find(current.begin(), current.end(), o) != current.end()) continue;
      current.push_back(o);
      descend();
      current.pop_back();
    }
  };
  descend();
  return out;
}

std::optional<std::vector<ObjectIndex>> policyObjects(const model::Domain& domain,
                                                      const model::ActionSchema& schema,
                                                      model::PolicyId policy,
                                                      const std::vector<ObjectIndex>& binding) {
  auto args = domain.policyArguments(schema, domain.policies.at(policy));
  if (!args) return std::nullopt;
  std::vector<ObjectIndex> objects;
  for (std::uint32_t i : *args) objects.push_back(binding.at(i));
  return objects;
}

LiteralSpace literalSpace(const model::Domain& domain, const model::ActionSchema& schema,
                          const std::vector<bool>& vocabulary,
                          const std::function<bool(const model::Literal&)>& admit) {
  LiteralSpace space;
  const auto n = static_cast<std::uint32_t>(schema.params.size());
  for (model::PredicateId p = 0; p < domain.predicates.size(); ++p) {
    if (p >= vocabulary.size() || !vocabulary[p]) continue;
    const model::Predicate& pred = domain.predicates[p];
    const std::size_t k = pred.params.size();
    // Each position is a parameter index or n (the wildcard); odometer over (n + 1)^k.
    std::vector<std::uint32_t> at(k, 0);
    while (true) {
      bool ok = true, any_param = false, any_wildcard = false;
      for (std::size_t i = 0; i < k && ok; ++i) {
        if (at[i] == n) {
          any_wildcard = true;
          continue;
        }
        any_param = true;
        ok = schema.params[at[i]].type.is_object &&
             domain.isSubtype(schema.params[at[i]].type.object_type, pred.params[i].type.object_type);
        for (std::size_t j = 0; j < i && ok; ++j) ok = at[j] != at[i];
      }
      if (ok && (k == 0 || any_param)) {
        Literal lit;
        lit.predicate = p;
        for (std::uint32_t v : at)
          lit.args.push_back(v == n ? Term{Term::Kind::Wildcard, 0, {}} : Term{Term::Kind::Param, v, {}});
        if (!admit || admit(lit))
          (any_wildcard ? space.wildcards : space.literals).push_back(std::move(lit));
      }
      std::size_t i = 0;
      while (i < k && ++at[i] == n + 1) at[i++] = 0;
      if (i == k) break;
    }
  }
  return space;
}

}  // namespace btgc::ground
