#include "compiler/ground/system_file.h"

#include <algorithm>
#include <map>
#include <set>
#include <variant>

#include <nlohmann/json.hpp>

#include "compiler/emit/btg_source.h"
#include "compiler/ground/report.h"

namespace btgc::ground {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "btgc-grounded-system";

std::string typeName(const model::Domain& d, model::TypeId t) {
  return t < d.types.size() ? d.nameOf(d.types[t].name) : "?";
}

json clause(const model::Domain& d, const model::ActionSchema& a,
            const std::vector<model::Literal>& literals) {
  json out = json::array();
  for (const model::Literal& l : literals) out.push_back(literalText(d, a, l));
  return out;
}

std::string predicateSignature(const model::Domain& d, model::PredicateId p) {
  const model::Predicate& pred = d.predicates.at(p);
  std::string out = d.nameOf(pred.name) + "(";
  for (std::size_t i = 0; i < pred.params.size(); ++i)
    out += (i ? ", " : "") + d.nameOf(pred.params[i].name) + ": " +
           typeName(d, pred.params[i].type.object_type);
  return out + ")";
}

}  // namespace

std::string systemJson(const GroundResult& r, const GroundOptions& options,
                       const SystemPaths& paths) {
  const model::Domain& d = *r.domain;
  json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["domain"] = d.name.valid() ? d.nameOf(d.name) : "";
  j["source"] = paths.source;
  j["complete"] = r.complete;
  j["consistent"] = r.consistent;
  j["seed"] = options.seed;
  // C: every predicate a verified action's model mentions (Alg. 2, last line).
  std::set<model::PredicateId> used;
  json actions = json::array();
  for (const GroundedAction& a : r.actions) {
    const model::ActionSchema& decl = a.schema.decl;
    if (a.status == ActionStatus::Verified)
      for (const auto* c : {&a.model.pre, &a.model.add, &a.model.del})
        for (const model::Literal& l : *c) used.insert(l.predicate);
    json params = json::array();
    for (const model::Parameter& p : decl.params)
      params.push_back({{"name", d.nameOf(p.name)}, {"type", typeName(d, p.type.object_type)}});
    json hyper = json::object();
    if (a.policy != model::kNone) {
      const model::PolicyTemplate& t = d.policies.at(a.policy);
      for (std::size_t i = 0; i < t.hyperparams.size() && i < a.hyperparameters.size(); ++i)
        hyper[d.nameOf(t.hyperparams[i].name)] = a.hyperparameters[i];
    }
    actions.push_back(
        {{"name", d.nameOf(decl.name)},
         {"status", actionStatusName(a.status)},
         {"derived", a.schema.derived},
         {"params", params},
         {"pre", clause(d, decl, a.model.pre)},
         {"add", clause(d, decl, a.model.add)},
         {"del", clause(d, decl, a.model.del)},
         {"policy", a.policy == model::kNone ? "" : d.nameOf(d.policies[a.policy].name)},
         {"hyperparameters", hyper},
         {"from_cache", a.from_cache},
         {"trials",
          {{"total", a.stats.trials},
           {"applicable", a.stats.applicable},
           {"consistent", a.stats.consistent},
           {"policy_failures", a.stats.policy_failures},
           {"unrealized", a.stats.unrealized},
           {"success_rate", a.stats.rate()}}},
         {"note", a.note}});
  }
  json conditions = json::array();
  for (model::PredicateId p : used) conditions.push_back(predicateSignature(d, p));
  j["conditions"] = conditions;
  j["actions"] = actions;
  json tasks = json::array();
  for (const TaskOutcome& t : r.tasks) {
    const model::TaskSet& set = d.task_sets.at(t.task_set);
    json task{{"task_set", d.nameOf(set.name)},
              {"task", d.nameOf(set.tasks.at(t.task).name)},
              {"planned", t.planned},
              {"plan", t.plan}};
    auto tree = paths.trees.find(t.name);
    if (tree != paths.trees.end()) task["tree"] = tree->second;
    if (!t.planned) task["missing"] = t.missing;
    tasks.push_back(task);
  }
  j["tasks"] = tasks;
  return j.dump(2) + "\n";
}

std::optional<SystemFile> readSystem(const std::string& text, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<SystemFile> {
    if (error) *error = why;
    return std::nullopt;
  };
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return fail("not JSON");
  if (j.value("format", "") != kFormat)
    return fail(std::string("not a grounded system (\"format\": \"") + kFormat + "\" expected)");
  if (j.value("version", 0) != 1) return fail("unsupported version " + j.value("version", json()).dump());
  SystemFile out;
  out.source = j.value("source", "");
  if (out.source.empty()) return fail("no \"source\": the grounded .btg file is missing");
  out.complete = j.value("complete", false);
  for (const json& a : j.value("actions", json::array())) {
    if (a.value("status", "") != "verified") continue;
    SystemFile::Choice c;
    c.policy = a.value("policy", "");
    const json hyperparameters = a.value("hyperparameters", json::object());
    for (const auto& [name, value] : hyperparameters.items())
      if (value.is_number()) c.hyperparameters[name] = value.get<double>();
    out.actions[a.value("name", "")] = std::move(c);
  }
  for (const json& t : j.value("tasks", json::array()))
    if (t.is_object() && t.contains("tree") && t["tree"].is_string())
      out.trees.push_back({t.value("task_set", ""), t.value("task", ""), t["tree"].get<std::string>()});
  return out;
}

std::optional<std::string> SystemFile::tree(const std::string& task_set,
                                            const std::string& task) const {
  std::optional<std::string> found;
  for (const TaskTree& t : trees) {
    if (t.task != task || (!task_set.empty() && t.task_set != task_set)) continue;
    if (found) return std::nullopt;
    found = t.tree;
  }
  return found;
}

namespace {

// `to` (absolute) relative to the directory `from` (absolute).
std::string relativeTo(const std::string& from, const std::string& to) {
  auto split = [](const std::string& p) {
    std::vector<std::string> parts;
    std::string part;
    for (char c : p) {
      if (c == '/') {
        if (!part.empty()) parts.push_back(part);
        part.clear();
      } else {
        part += c;
      }
    }
    if (!part.empty()) parts.push_back(part);
    return parts;
  };
  std::vector<std::string> a = split(from), b = split(to);
  std::size_t common = 0;
  while (common < a.size() && common < b.size() && a[common] == b[common]) ++common;
  std::string out;
  for (std::size_t i = common; i < a.size(); ++i) out += "../";
  for (std::size_t i = common; i < b.size(); ++i) out += (i > common ? "/" : "") + b[i];
  return out.empty() ? "." : out;
}

}  // namespace

std::string groundedSource(const GroundResult& r, const GroundedSourceInput& in) {
  const model::Domain& d = *r.domain;
  std::vector<emit::SourceEdit> edits;
  const FileId root = in.root_ast ? in.root_ast->file : kNoFile;

  // Imports that resolve next to the root file must still resolve from the output folder.
  if (in.root_ast && in.fs)
    for (const ast::ImportDecl& imp : in.root_ast->imports) {
      std::string beside = in.fs->normalize(in.root_dir + "/" + imp.path);
      FileSystem::Status status;
      std::string reason;
      if (!in.fs->read(beside, status, reason)) continue;  // from -I or the stdlib: unchanged
      edits.push_back({imp.span, "import \"" + relativeTo(in.fs->normalize(in.output_dir), beside) + "\";"});
    }

  // Initial atoms the models need and the author did not mention, after the last init literal.
  for (std::size_t t = 0; t < r.init_completions.size() && t < d.task_sets.size(); ++t) {
    const std::vector<model::GroundLiteral>& extra = r.init_completions[t];
    Span last;
    for (const model::GroundLiteral& l : d.task_sets[t].init)
      if (l.span.valid() && l.span.file == root && (!last.valid() || l.span.end > last.end)) last = l.span;
    if (extra.empty() || !last.valid()) continue;
    std::string text = ",\n        // sensed by btgc ground:\n        ";
    for (std::size_t i = 0; i < extra.size(); ++i)
      text += (i ? ", " : "") + d.toString(extra[i], d.task_sets[t]);
    edits.push_back({Span{root, last.end, last.end}, text});
  }

  // The whole declaration of each action of the root file (the model keeps only its name's span).
  std::map<std::string, Span> declared;
  if (in.root_ast)
    for (const ast::TopLevel& top : in.root_ast->decls)
      if (const auto* action = std::get_if<ast::ActionDecl>(&top.decl))
        declared[action->name.text] = action->span;

  std::string appended;
  for (const GroundedAction& a : r.actions) {
    model::ActionSchema decl = a.schema.decl;
    auto found = declared.find(d.nameOf(decl.name));
    bool added = a.schema.derived || a.schema.specialized;
    bool in_root = found != declared.end() && !added;
    if (in_root) decl.span = found->second;
    if (a.status == ActionStatus::Verified) {
      decl.pre = {false, a.model.pre, {}};
      decl.add = {false, a.model.add, {}};
      decl.del = {false, a.model.del, {}};
      decl.policies.erase(std::remove(decl.policies.begin(), decl.policies.end(), a.policy),
                          decl.policies.end());
      decl.policies.insert(decl.policies.begin(), a.policy);
      std::string comment = std::string(a.schema.hasHoles() ? "grounded" : "verified") +
                            " by btgc ground: " + policyCall(d, a.policy, a.hyperparameters);
      if (a.stats.applicable)
        comment += ", consistent in " + std::to_string(a.stats.consistent) + "/" +
                   std::to_string(a.stats.applicable) + " trials";
      std::string text = emit::ActionSource(d, decl, comment);
      if (in_root) edits.push_back({decl.span, text});  // the comment lands above `action`
      else if (added) appended += "\n" + text;
      continue;
    }
    if (!in_root) continue;
    std::string why = a.note.empty() ? actionStatusName(a.status) : a.note;
    if (r.complete) {
      // Not needed by any task: kept as a comment so that grounding again has nothing to do.
      std::string original = in.root->text().substr(decl.span.begin, decl.span.end - decl.span.begin);
      std::string commented = "// btgc ground: not verified (" + why + "); no task needs it:\n";
      std::size_t start = 0;
      while (start <= original.size()) {
        std::size_t end = original.find('\n', start);
        if (end == std::string::npos) end = original.size();
        commented += "// " + original.substr(start, end - start) + "\n";
        start = end + 1;
      }
      edits.push_back({decl.span, commented});
    } else {
      edits.push_back({Span{decl.span.file, decl.span.begin, decl.span.begin},
                       "// btgc ground: not verified: " + why + "\n"});
    }
  }
  if (!appended.empty())
    edits.push_back({Span{}, "// Actions btgc ground added: derived from policy templates, or narrowed copies of others.\n" +
                                 appended.substr(1)});
  return emit::EditSource(in.root ? in.root->text() : std::string(), std::move(edits));
}

}  // namespace btgc::ground
