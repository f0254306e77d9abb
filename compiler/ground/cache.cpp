#include "compiler/ground/cache.h"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "compiler/ground/trial_pool.h"

namespace btgc::ground {

using nlohmann::json;
using model::Literal;
using model::Term;

namespace {

constexpr const char* kFormat = "btgc-ground-cache/1";

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string exprText(const model::Domain& d, const model::PolicyTemplate& p,
                     const model::PolicyExpr& e) {
  using K = model::PolicyExpr::Kind;
  std::string out;
  switch (e.kind) {
    case K::Quantity: return number(e.value) + model::siUnit(e.quantity);
    case K::ObjectParam: return e.index < p.params.size() ? d.nameOf(p.params[e.index].name) : "?";
    case K::HyperParam:
      return e.index < p.hyperparams.size() ? d.nameOf(p.hyperparams[e.index].name) : "?";
    case K::Keypoint:
      return (e.index < p.params.size() ? d.nameOf(p.params[e.index].name) : "?") + "." +
             (e.keypoint.valid() ? d.nameOf(e.keypoint) : "?");
    case K::String: return "\"" + e.text + "\"";
    case K::Call:
      out = e.index < d.primitives.size() ? d.nameOf(d.primitives[e.index].name) : "?";
      break;
    case K::Tuple: break;
  }
  out += "(";
  for (std::size_t i = 0; i < e.args.size(); ++i) out += (i ? ", " : "") + exprText(d, p, e.args[i]);
  return out + ")";
}

std::string typeName(const model::Domain& d, model::TypeId t) {
  return t < d.types.size() ? d.nameOf(d.types[t].name) : "?";
}

json literalsToJson(const model::Domain& d, const std::vector<model::Parameter>& params,
                    const std::vector<Literal>& literals) {
  json out = json::array();
  for (const Literal& l : literals) {
    json args = json::array();
    for (const Term& t : l.args) {
      if (t.kind == Term::Kind::Wildcard) args.push_back("_");
      else if (t.kind == Term::Kind::Constant) args.push_back("=" + d.nameOf(t.constant));
      else args.push_back(t.param < params.size() ? d.nameOf(params[t.param].name) : "?");
    }
    out.push_back({{"predicate", d.nameOf(d.predicates.at(l.predicate).name)},
                   {"args", args},
                   {"negated", l.negated}});
  }
  return out;
}

std::optional<std::vector<Literal>> literalsFromJson(const model::Domain& d,
                                                     const std::vector<model::Parameter>& params,
                                                     const json& j) {
  std::vector<Literal> out;
  if (!j.is_array()) return std::nullopt;
  for (const json& e : j) {
    Literal l;
    auto p = d.findPredicate(e.value("predicate", ""));
    if (!p) return std::nullopt;
    l.predicate = *p;
    l.negated = e.value("negated", false);
    for (const json& a : e.value("args", json::array())) {
      std::string s = a.get<std::string>();
      if (s == "_") {
        l.args.push_back(Term{Term::Kind::Wildcard, 0, {}});
      } else if (!s.empty() && s[0] == '=') {
        Symbol c = d.symbols.find(s.substr(1));
        if (!c.valid()) return std::nullopt;
        l.args.push_back(Term{Term::Kind::Constant, 0, c});
      } else {
        std::optional<std::uint32_t> index;
        for (std::uint32_t i = 0; i < params.size(); ++i)
          if (d.nameOf(params[i].name) == s) index = i;
        if (!index) return std::nullopt;
        l.args.push_back(Term{Term::Kind::Param, *index, {}});
      }
    }
    if (l.args.size() != d.predicates[l.predicate].params.size()) return std::nullopt;
    out.push_back(std::move(l));
  }
  return out;
}

std::string sceneFingerprint(const model::Domain& d, const model::Scene& s) {
  std::ostringstream out;
  out << d.nameOf(s.name) << "{";
  for (const model::SceneBody& b : s.bodies) {
    out << d.nameOf(b.name) << ":" << typeName(d, b.type) << ":" << int(b.role) << ":"
        << int(b.shape.kind) << ":" << b.shape.urdf_as_written;
    for (double v : b.shape.size) out << "," << number(v);
    for (double v : b.pose.position) out << "," << number(v);
    out << "," << number(b.pose.yaw) << "," << number(b.mass);
    for (const auto& [k, v] : b.keypoints)
      out << ";" << d.nameOf(k) << "=" << number(v[0]) << "," << number(v[1]) << "," << number(v[2]);
    for (const model::BodyProperty& p : b.properties)
      out << ";" << d.nameOf(p.key) << "=" << number(p.value) << p.text;
    out << "|";
  }
  return out.str() + "}";
}

}  // namespace

std::string policyFingerprint(const model::Domain& d, const model::PolicyTemplate& p) {
  std::ostringstream out;
  out << "policy " << d.nameOf(p.name) << "(";
  for (const model::Parameter& q : p.params)
    out << d.nameOf(q.name) << ":" << typeName(d, q.type.object_type) << ",";
  out << "){";
  for (const model::HyperParam& h : p.hyperparams) {
    out << "param " << d.nameOf(h.name) << ":" << model::valueKindName(h.kind);
    if (h.range) out << "[" << number(h.range->first) << "," << number(h.range->second) << "]";
    for (double c : h.choices) out << "|" << number(c);
    out << "=" << number(h.default_value) << ";";
  }
  for (const model::PolicyStep& s : p.steps) {
    out << (s.primitive < d.primitives.size() ? d.nameOf(d.primitives[s.primitive].name) : "?")
        << "(";
    for (const model::PolicyExpr& e : s.args) out << exprText(d, p, e) << ",";
    out << ");";
  }
  return out.str() + "}";
}

std::string cacheKey(const GroundingContext& ctx, std::uint32_t schema) {
  const model::Domain& d = ctx.domain;
  const Schema& s = ctx.schemas.at(schema).schema;
  std::ostringstream text;
  text << "v1|" << (s.derived ? "derived " : "action ") << s.name(d) << "(";
  // A derived schema's parameters are its template's: the key must not change when it gains one.
  const std::size_t own = s.decl.params.size() - (s.derived ? s.extensions : 0);
  for (std::size_t i = 0; i < own; ++i) {
    const model::Parameter& p = s.decl.params[i];
    text << d.nameOf(p.name) << ":" << typeName(d, p.type.object_type) << ",";
  }
  text << ")";
  const ActionModel given = s.given();
  auto clause = [&](const char* name, const model::LiteralSet& set, const std::vector<Literal>& lits) {
    text << name << (set.hole ? "?" : "");
    for (const Literal& l : lits) text << literalText(d, s.decl, l) << ";";
  };
  clause("pre:", s.decl.pre, given.pre);
  clause("add:", s.decl.add, given.add);
  clause("del:", s.decl.del, given.del);
  for (model::PolicyId p : s.decl.policies) text << policyFingerprint(d, d.policies[p]);
  for (model::PredicateId p = 0; p < d.predicates.size(); ++p) {
    if (!ctx.vocabulary[p]) continue;
    const model::Predicate& pred = d.predicates[p];
    text << "pred " << d.nameOf(pred.name) << "(";
    for (const model::Parameter& q : pred.params) text << typeName(d, q.type.object_type) << ",";
    text << ")";
    if (pred.sense) text << "sense " << d.nameOf(d.senses[pred.sense->sense].name);
  }
  for (const model::TaskSet& set : d.task_sets)
    if (set.scene != model::kNone) text << sceneFingerprint(d, d.scenes[set.scene]);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hashText(text.str())));
  return hex;
}

bool VerifiedCache::parse(const std::string& text, std::string* error) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kFormat) {
    if (error) *error = "not a btgc grounding cache (" + std::string(kFormat) + ")";
    return false;
  }
  entries_.clear();
  const json actions = j.value("actions", json::object());  // items() must not outlive it
  for (const auto& [key, value] : actions.items()) entries_[key] = value.dump();
  return true;
}

std::string VerifiedCache::serialize() const {
  json actions = json::object();
  for (const auto& [key, text] : entries_) actions[key] = json::parse(text);
  return json{{"format", kFormat}, {"actions", actions}}.dump(2) + "\n";
}

std::optional<CachedAction> VerifiedCache::find(const std::string& key, const model::Domain& d,
                                                const Schema& schema) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) return std::nullopt;
  json j = json::parse(it->second, nullptr, false);
  if (j.is_discarded() || j.value("action", "") != schema.name(d)) return std::nullopt;
  CachedAction out;
  for (const json& p : j.value("params", json::array())) {
    model::Parameter param;
    param.name = d.symbols.find(p.value("name", ""));
    auto type = d.findType(p.value("type", ""));
    if (!param.name.valid() || !type) return std::nullopt;
    param.type.object_type = *type;
    out.params.push_back(param);
  }
  auto pre = literalsFromJson(d, out.params, j.value("pre", json::array()));
  auto add = literalsFromJson(d, out.params, j.value("add", json::array()));
  auto del = literalsFromJson(d, out.params, j.value("del", json::array()));
  auto policy = d.findPolicy(j.value("policy", ""));
  if (!pre || !add || !del || !policy) return std::nullopt;
  out.verified.model = {*pre, *add, *del};
  out.verified.policy = *policy;
  out.verified.hyperparameters = j.value("hyperparameters", std::vector<double>{});
  out.verified.from_cache = true;
  const json& st = j.value("stats", json::object());
  out.stats.trials = st.value("trials", std::size_t{0});
  out.stats.applicable = st.value("applicable", std::size_t{0});
  out.stats.consistent = st.value("consistent", std::size_t{0});
  out.stats.policy_failures = st.value("policy_failures", std::size_t{0});
  out.stats.unrealized = st.value("unrealized", std::size_t{0});
  return out;
}

void VerifiedCache::put(const std::string& key, const model::Domain& d, const Schema& schema,
                        const CachedAction& a) {
  json params = json::array();
  for (const model::Parameter& p : a.params)
    params.push_back({{"name", d.nameOf(p.name)}, {"type", typeName(d, p.type.object_type)}});
  json j{{"action", schema.name(d)},
         {"params", params},
         {"pre", literalsToJson(d, a.params, a.verified.model.pre)},
         {"add", literalsToJson(d, a.params, a.verified.model.add)},
         {"del", literalsToJson(d, a.params, a.verified.model.del)},
         {"policy", d.nameOf(d.policies.at(a.verified.policy).name)},
         {"hyperparameters", a.verified.hyperparameters},
         {"stats",
          {{"trials", a.stats.trials},
           {"applicable", a.stats.applicable},
           {"consistent", a.stats.consistent},
           {"policy_failures", a.stats.policy_failures},
           {"unrealized", a.stats.unrealized}}}};
  entries_[key] = j.dump();
}

}  // namespace btgc::ground
