#include "compiler/model/domain.h"

#include <cstdio>

namespace btgc::model {

const char* valueKindName(ValueKind kind) {
  switch (kind) {
    case ValueKind::Scalar: return "scalar";
    case ValueKind::Length: return "length";
    case ValueKind::Angle: return "angle";
    case ValueKind::Mass: return "mass";
    case ValueKind::Duration: return "duration";
    case ValueKind::Point: return "point";
    case ValueKind::String: return "string";
  }
  return "?";
}

const char* siUnit(ValueKind kind) {
  switch (kind) {
    case ValueKind::Length: return "m";
    case ValueKind::Angle: return "rad";
    case ValueKind::Mass: return "kg";
    case ValueKind::Duration: return "s";
    default: return "";
  }
}

std::string formatQuantity(double si_value, ValueKind kind) {
  char buffer[32];
  // %g with 6 significant digits: stable across platforms and short enough for messages.
  std::snprintf(buffer, sizeof buffer, "%g", si_value == 0 ? 0.0 : si_value);
  return buffer + std::string(siUnit(kind));
}

std::optional<ObjectIndex> TaskSet::findObject(Symbol name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == name) return static_cast<ObjectIndex>(i);
  return std::nullopt;
}

bool Domain::isSubtype(TypeId sub, TypeId super) const {
  // Bounded by the number of types, so a malformed (cyclic) parent chain cannot loop forever.
  for (std::size_t steps = 0; sub < types.size() && steps <= types.size(); ++steps) {
    if (sub == super) return true;
    sub = types[sub].parent;
  }
  return false;
}

bool Domain::hasKeypoint(TypeId type, Symbol keypoint) const {
  for (std::size_t steps = 0; type < types.size() && steps <= types.size(); ++steps) {
    for (Symbol k : types[type].keypoints)
      if (k == keypoint) return true;
    type = types[type].parent;
  }
  return false;
}

namespace {
template <typename T>
std::optional<std::uint32_t> findByName(const SymbolTable& symbols, const std::vector<T>& items,
                                        std::string_view name) {
  Symbol s = symbols.find(name);
  if (!s.valid()) return std::nullopt;
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == s) return static_cast<std::uint32_t>(i);
  return std::nullopt;
}
}  // namespace

std::optional<TypeId> Domain::findType(std::string_view name) const {
  return findByName(symbols, types, name);
}
std::optional<PredicateId> Domain::findPredicate(std::string_view name) const {
  return findByName(symbols, predicates, name);
}
std::optional<ActionId> Domain::findAction(std::string_view name) const {
  return findByName(symbols, actions, name);
}
std::optional<PolicyId> Domain::findPolicy(std::string_view name) const {
  return findByName(symbols, policies, name);
}
std::optional<std::uint32_t> Domain::findTaskSet(std::string_view name) const {
  return findByName(symbols, task_sets, name);
}

std::vector<ObjectIndex> Domain::objectsOfType(const TaskSet& set, TypeId type) const {
  std::vector<ObjectIndex> result;
  for (std::size_t i = 0; i < set.objects.size(); ++i)
    if (isSubtype(set.objects[i].type, type)) result.push_back(static_cast<ObjectIndex>(i));
  return result;
}

std::optional<std::vector<std::uint32_t>> Domain::policyArguments(
    const ActionSchema& action, const PolicyTemplate& policy) const {
  std::vector<std::uint32_t> binding;
  for (const Parameter& p : policy.params) {
    std::uint32_t found = kNone;
    for (std::size_t i = 0; i < action.params.size(); ++i)
      if (action.params[i].name == p.name) found = static_cast<std::uint32_t>(i);
    if (found == kNone) return std::nullopt;
    const ParamType& given = action.params[found].type;
    if (given.is_object != p.type.is_object) return std::nullopt;
    if (given.is_object && !isSubtype(given.object_type, p.type.object_type)) return std::nullopt;
    binding.push_back(found);
  }
  return binding;
}

namespace {
std::string predicateName(const Domain& d, PredicateId id) {
  return id < d.predicates.size() ? d.nameOf(d.predicates[id].name) : std::string("?");
}
}  // namespace

std::string Domain::toString(const GroundLiteral& lit, const TaskSet& set) const {
  std::string out = lit.negated ? "not " : "";
  out += predicateName(*this, lit.predicate) + "(";
  for (std::size_t i = 0; i < lit.args.size(); ++i) {
    if (i) out += ", ";
    out += lit.args[i] < set.objects.size() ? nameOf(set.objects[lit.args[i]].name) : "?";
  }
  return out + ")";
}

std::string Domain::toString(const Literal& lit, const ActionSchema& action) const {
  std::string out = lit.negated ? "not " : "";
  out += predicateName(*this, lit.predicate) + "(";
  for (std::size_t i = 0; i < lit.args.size(); ++i) {
    if (i) out += ", ";
    const Term& t = lit.args[i];
    switch (t.kind) {
      case Term::Kind::Param:
        out += t.param < action.params.size() ? nameOf(action.params[t.param].name) : "?";
        break;
      case Term::Kind::Constant: out += t.constant.valid() ? nameOf(t.constant) : "?"; break;
      case Term::Kind::Wildcard: out += "_"; break;
    }
  }
  return out + ")";
}

bool sameAtomPattern(const Literal& a, const Literal& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    const Term &x = a.args[i], &y = b.args[i];
    if (x.kind != y.kind || (x.kind == Term::Kind::Param && x.param != y.param) ||
        (x.kind == Term::Kind::Constant && x.constant != y.constant))
      return false;
  }
  return true;
}

}  // namespace btgc::model
