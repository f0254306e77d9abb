#include "compiler/check/check_context.h"

#include <algorithm>

#include "compiler/base/edit_distance.h"

namespace btgc::check {

using model::ParamType;
using model::TypeId;
using model::ValueKind;

const char* declKindName(DeclKind kind) {
  switch (kind) {
    case DeclKind::Type: return "type";
    case DeclKind::Sense: return "sense";
    case DeclKind::Primitive: return "primitive";
    case DeclKind::Predicate: return "predicate";
    case DeclKind::Action: return "action";
    case DeclKind::Policy: return "policy template";
    case DeclKind::Scene: return "scene";
    case DeclKind::TaskSet: return "task set";
    case DeclKind::BuiltinType: return "built-in type";
    case DeclKind::ValueKind: return "value kind";
  }
  return "?";
}

// ---------- value kinds

namespace {
struct ValueKindName {
  const char* name;
  ValueKind kind;
};
constexpr ValueKindName kValueKinds[] = {
    {"scalar", ValueKind::Scalar}, {"length", ValueKind::Length},
    {"angle", ValueKind::Angle},   {"mass", ValueKind::Mass},
    {"duration", ValueKind::Duration}, {"point", ValueKind::Point},
    {"string", ValueKind::String},
};
}  // namespace

std::optional<ValueKind> valueKindFromName(std::string_view name) {
  for (const auto& v : kValueKinds)
    if (name == v.name) return v.kind;
  return std::nullopt;
}

const std::vector<std::string>& valueKindNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& v : kValueKinds) out.push_back(v.name);
    return out;
  }();
  return names;
}

std::string withArticle(ValueKind kind) {
  return (kind == ValueKind::Angle ? "an " : "a ") + std::string(model::valueKindName(kind));
}

void addDidYouMean(Diagnostic& d, const std::string& suggestion, const std::vector<Span>& uses) {
  d.hint = "did you mean '" + suggestion + "'?";
  for (Span use : uses) d.fixes.push_back({use, suggestion, "replace with '" + suggestion + "'"});
}

// ---------- unknown names, one diagnostic per name and declaration

void UnknownNames::add(DiagnosticKind kind, const ast::Name& use,
                       const std::vector<std::string>& candidates, std::vector<std::string> args,
                       std::string hint) {
  auto [it, fresh] = index_.emplace(std::make_pair(kind, use.text), entries_.size());
  if (!fresh) {
    entries_[it->second].uses.push_back(use.span);
    return;
  }
  if (args.empty()) args.push_back(use.text);
  entries_.push_back({kind, use.text, std::move(args), std::move(hint),
                      closestName(use.text, candidates), {use.span}});
}

UnknownNames::~UnknownNames() {
  for (const Entry& e : entries_) {
    Diagnostic& d = sink_.report(e.kind, e.uses.front(), e.args);
    if (e.suggestion) addDidYouMean(d, *e.suggestion, e.uses);
    if (!e.hint.empty()) d.hint = d.hint.empty() ? e.hint : d.hint + " (" + e.hint + ")";
    for (std::size_t i = 1; i < e.uses.size(); ++i) d.notes.push_back({e.uses[i], "also used here"});
  }
}

// ---------- queries

std::optional<std::uint32_t> CheckContext::find(const std::string& name, DeclKind kind) const {
  auto it = globals.find(name);
  if (it == globals.end() || it->second.kind != kind) return std::nullopt;
  return it->second.index;
}

const std::vector<std::string>& CheckContext::namesOf(DeclKind kind) const {
  auto& [built_from, names] = names_of_kind[kind];
  if (built_from == globals.size()) return names;
  names.clear();
  for (const auto& [name, ref] : globals)
    if (ref.kind == kind) names.push_back(name);
  std::sort(names.begin(), names.end());  // deterministic tie-breaking in closestName
  built_from = globals.size();
  return names;
}

std::string CheckContext::otherKindHint(const std::string& name, DeclKind wanted) const {
  auto it = globals.find(name);
  if (it == globals.end() || it->second.kind == wanted) return {};
  return "'" + name + "' is a " + declKindName(it->second.kind) + ", not a " + declKindName(wanted);
}

bool CheckContext::compatible(TypeId sub, TypeId super) const {
  auto broken = [&](TypeId t) {
    return t == kErrorType || (t < broken_type.size() && broken_type[t]);
  };
  return broken(sub) || broken(super) || domain.isSubtype(sub, super);
}

std::string CheckContext::typeName(TypeId type) const {
  if (type >= domain.types.size()) return "?";
  return domain.nameOf(domain.types[type].name);
}

std::string CheckContext::paramTypeName(const ParamType& type) const {
  return type.is_object ? typeName(type.object_type) : model::valueKindName(type.value);
}

std::string CheckContext::text(Span span) const {
  if (!span.valid() || span.file >= sources.size()) return {};
  const std::string& all = sources.file(span.file).text();
  if (span.begin >= all.size() || span.end < span.begin) return {};
  std::string out = all.substr(span.begin, std::min<std::size_t>(span.end - span.begin, 60));
  std::replace(out.begin(), out.end(), '\n', ' ');
  return out;
}

// ---------- resolution

TypeId CheckContext::resolveObjectType(const ast::Name& name, UnknownNames& unknown) {
  if (auto t = find(name.text, DeclKind::Type)) return *t;
  if (name.text == "object") return 0;
  if (valueKindFromName(name.text)) {
    diags.report(DiagnosticKind::NotAnObjectType, name.span, {name.text}).hint =
        "value kinds are for primitive parameters and policy hyperparameters; "
        "objects have declared types";
    return kErrorType;
  }
  std::vector<std::string> candidates = namesOf(DeclKind::Type);
  candidates.push_back("object");
  unknown.add(DiagnosticKind::UnknownType, name, candidates, {},
              otherKindHint(name.text, DeclKind::Type));
  return kErrorType;
}

std::optional<ParamType> CheckContext::resolveParamType(const ast::Name& name,
                                                        bool values_allowed,
                                                        UnknownNames& unknown) {
  if (values_allowed) {
    if (auto v = valueKindFromName(name.text)) return ParamType{false, 0, *v};
    if (!find(name.text, DeclKind::Type) && name.text != "object") {
      std::vector<std::string> candidates = namesOf(DeclKind::Type);
      candidates.push_back("object");
      for (const auto& v : valueKindNames()) candidates.push_back(v);
      unknown.add(DiagnosticKind::UnknownType, name, candidates, {},
                  otherKindHint(name.text, DeclKind::Type));
      return std::nullopt;
    }
  }
  TypeId t = resolveObjectType(name, unknown);
  if (t == kErrorType) return std::nullopt;
  return ParamType{true, t, ValueKind::Scalar};
}

std::optional<model::PredicateId> CheckContext::resolveLiteralPredicate(const ast::Literal& lit,
                                                                        UnknownNames& unknown) {
  auto predicate = find(lit.predicate.text, DeclKind::Predicate);
  if (!predicate) {
    unknown.add(DiagnosticKind::UnknownPredicate, lit.predicate, namesOf(DeclKind::Predicate), {},
                otherKindHint(lit.predicate.text, DeclKind::Predicate));
    return std::nullopt;
  }
  const model::Predicate& p = domain.predicates[*predicate];
  if (lit.args.size() != p.params.size()) {
    diags.report(DiagnosticKind::ArityMismatch, lit.span,
                 {"predicate", lit.predicate.text, std::to_string(p.params.size()),
                  std::to_string(lit.args.size())})
        .notes.push_back({p.span, "declared here"});
    return std::nullopt;
  }
  return *predicate;
}

std::vector<model::Parameter> CheckContext::resolveParams(const std::vector<ast::Param>& params,
                                                          bool values_allowed,
                                                          UnknownNames& unknown) {
  std::vector<model::Parameter> out;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ast::Param& p = params[i];
    for (std::size_t j = 0; j < i; ++j)
      if (params[j].name.text == p.name.text) {
        reportDuplicate("parameter", p.name, params[j].name.span);
        break;
      }
    model::Parameter param;
    param.name = intern(p.name.text);
    param.span = p.name.span;
    auto type = resolveParamType(p.type, values_allowed, unknown);
    param.type = type ? *type : ParamType{true, kErrorType, ValueKind::Scalar};
    out.push_back(param);
  }
  return out;
}

void CheckContext::reportDuplicate(const std::string& what, const ast::Name& name, Span previous) {
  Diagnostic& d = diags.report(DiagnosticKind::DuplicateDeclaration, name.span, {what, name.text});
  if (previous.valid()) {
    d.notes.push_back({previous, "previously declared here"});
    d.hint = "rename one of them";
  } else {
    d.hint = "'" + name.text + "' is built in; choose another name";
  }
}

void CheckContext::recordBareNumber(double value, ValueKind expected, Span span) {
  if (value == 0) return;  // 0 is 0 in every unit
  switch (expected) {
    case ValueKind::Length: case ValueKind::Angle: case ValueKind::Mass: case ValueKind::Duration:
      domain.bare_numbers.push_back({value, expected, span});
      break;
    default: break;
  }
}

}  // namespace btgc::check
