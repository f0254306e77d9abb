#include "compiler/ground/llm_proposer.h"

#include <regex>
#include <set>
#include <sstream>
#include <variant>

#include "compiler/check/check.h"
#include "compiler/emit/btg_source.h"
#include "compiler/ground/llm_client.h"
#include "compiler/ground/report.h"

namespace btgc::ground {

using model::Literal;
using model::Term;

const char* const kLlmSystemPrompt =
    "You write action models for a behavior-tree system, in the .btg language. An action model "
    "has a precondition (pre), add effects (add) and delete effects (del), literals over the "
    "action's parameters:\n"
    "action Stack(r: arm, x: block, s: block) {\n"
    "  pre: Holding(r, x), Clear(s);\n"
    "  add: On(x, s), HandEmpty(r);\n"
    "  del: Holding(r, x), Clear(s);\n"
    "  policy: place_on;\n"
    "}\n"
    "Rules: use only the predicates you are given; keep each action's name, parameters and "
    "policy line exactly; `not` is allowed only in pre; `_` (any object) only in del, e.g. "
    "`del: On(x, _);`. A model is right when the policy, started where pre holds, ends with pre "
    "and add true and del false, and the actions together reach every goal. Answer with the "
    "action declarations only.";

namespace {

std::string typeName(const model::Domain& d, model::TypeId t) {
  return t < d.types.size() ? d.nameOf(d.types[t].name) : "?";
}

// The declaration of a schema with the model in place (or its holes, without one).
std::string declaration(const GroundingContext& ctx, std::uint32_t i, const ActionModel* m) {
  model::ActionSchema decl = ctx.schemas[i].schema.decl;
  if (m) {
    decl.pre = {false, m->pre, {}};
    decl.add = {false, m->add, {}};
    decl.del = {false, m->del, {}};
  }
  return emit::ActionSource(ctx.domain, decl);
}

// A few trials of a schema, as "Pick(panda, a, table) from {...}: ran; made true ...".
std::string evidence(const GroundingContext& ctx, std::uint32_t schema, std::size_t limit) {
  std::ostringstream out;
  std::size_t shown = 0;
  const model::ActionSchema& decl = ctx.schemas[schema].schema.decl;
  for (std::size_t id : ctx.schemas[schema].trials) {
    if (shown >= limit) break;
    const TrialRecord& r = ctx.log[id];
    if (!r.result.realized) continue;
    const model::TaskSet& set = ctx.taskSet(r.task_set);
    std::vector<std::string> made_true, made_false;
    for (const Atom& a : r.result.end.atoms())
      if (!r.result.start.holds(a) && ctx.relevant(r.task_set, a)) made_true.push_back(atomText(ctx.domain, set, a));
    for (const Atom& a : r.result.start.atoms())
      if (!r.result.end.holds(a) && ctx.relevant(r.task_set, a)) made_false.push_back(atomText(ctx.domain, set, a));
    out << "- " << bindingText(ctx.domain, set, decl, r.binding) << " from "
        << stateText(ctx.domain, set, ctx.relevantPart(r.task_set, r.result.start)) << ": ";
    if (!r.result.policy_succeeded) out << "the policy failed (" << r.result.failure_reason << ")";
    else out << "the policy ran through";
    auto list = [&](const char* what, const std::vector<std::string>& atoms) {
      if (atoms.empty()) return;
      out << "; " << what;
      for (std::size_t k = 0; k < atoms.size(); ++k) out << (k ? ", " : " ") << atoms[k];
    };
    list("became true:", made_true);
    list("became false:", made_false);
    if (made_true.empty() && made_false.empty()) out << "; nothing changed";
    out << "\n";
    ++shown;
  }
  return out.str();
}

std::string vocabulary(const GroundingContext& ctx) {
  std::ostringstream out;
  // Every predicate the world senses, not only the engine's current vocabulary: the chat model
  // proposes before any trial has shown which of them (Holding, say) the policies change.
  for (model::PredicateId p = 0; p < ctx.domain.predicates.size(); ++p) {
    if (!ctx.observable[p]) continue;
    const model::Predicate& pred = ctx.domain.predicates[p];
    out << "- " << ctx.domain.nameOf(pred.name) << "(";
    for (std::size_t i = 0; i < pred.params.size(); ++i)
      out << (i ? ", " : "") << ctx.domain.nameOf(pred.params[i].name) << ": "
          << typeName(ctx.domain, pred.params[i].type.object_type);
    out << ")\n";
  }
  return out.str();
}

std::string taskSets(const GroundingContext& ctx) {
  std::ostringstream out;
  for (const model::TaskSet& set : ctx.domain.task_sets) {
    out << "Task set " << ctx.domain.nameOf(set.name) << ". Objects:";
    for (std::size_t o = 0; o < set.objects.size(); ++o)
      out << (o ? ", " : " ") << ctx.domain.nameOf(set.objects[o].name) << ": "
          << typeName(ctx.domain, set.objects[o].type);
    out << ".\nInitially:";
    bool first = true;
    for (const model::GroundLiteral& l : set.init) {
      out << (first ? " " : ", ") << ctx.domain.toString(l, set);
      first = false;
    }
    out << ".\n";
    for (const model::Task& t : set.tasks) {
      out << "Goal " << ctx.domain.nameOf(t.name) << ":";
      for (std::size_t g = 0; g < t.goal.size(); ++g)
        out << (g ? ", " : " ") << ctx.domain.toString(t.goal[g], set);
      out << ".\n";
    }
  }
  return out.str();
}

}  // namespace

std::string proposalPrompt(const GroundingContext& ctx, const PlanCheck* check,
                           const std::vector<std::uint32_t>& targets) {
  std::ostringstream out;
  out << taskSets(ctx) << "\nPredicates:\n" << vocabulary(ctx);
  out << "\nActions with a model that works (keep them as they are):\n";
  for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i)
    if (ctx.schemas[i].verified) out << declaration(ctx, i, &ctx.schemas[i].verified->model);
  if (check && !check->failed.empty()) {
    out << "\nThe planner cannot solve these goals with the actions so far:\n";
    for (const TaskOutcome& t : check->tasks)
      if (!t.planned) out << "- " << t.name << ": " << t.missing << "\n";
  }
  out << "\nWrite the models of these actions (`?` marks what is missing):\n";
  for (std::uint32_t i : targets) {
    const SchemaState& s = ctx.schemas[i];
    out << declaration(ctx, i, nullptr);  // as written: holes, defects and all
    if (!s.rejected.empty()) out << "(rejected before: " << s.rejected.back() << ")\n";
    std::string e = evidence(ctx, i, 6);
    if (!e.empty()) out << "What its policy did in trials:\n" << e;
  }
  return out.str();
}

std::string refinementPrompt(const GroundingContext& ctx, std::uint32_t schema,
                             const ActionModel& model, const VerificationOutcome& outcome) {
  std::ostringstream out;
  out << taskSets(ctx) << "\nPredicates:\n" << vocabulary(ctx);
  out << "\nNo policy matches this model: " << outcome.why << ".\n"
      << declaration(ctx, schema, &model) << "Its trials:\n" << evidence(ctx, schema, 10)
      << "\nWrite the corrected declaration of " << ctx.schemas[schema].schema.name(ctx.domain)
      << " (for example a missing precondition, a wrong effect, or a stale `del: P(x, _)`).\n";
  return out.str();
}

CheckedAnswer checkAnswer(const GroundingContext& ctx, const LlmOptions& options,
                          const std::string& answer) {
  CheckedAnswer out;
  // The declarations: inside a ``` fence when there is one.
  std::string code = answer;
  if (std::size_t fence = answer.find("```"); fence != std::string::npos) {
    std::size_t start = answer.find('\n', fence);
    std::size_t end = answer.find("```", start == std::string::npos ? fence + 3 : start);
    code = answer.substr(start == std::string::npos ? fence + 3 : start + 1,
                         end == std::string::npos ? std::string::npos : end - start - 1);
  }
  std::set<std::string> named;
  static const std::regex kAction(R"(\baction\s+([A-Za-z_][A-Za-z0-9_]*))");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), kAction); it != std::sregex_iterator(); ++it)
    named.insert((*it)[1]);
  if (named.empty()) {
    out.diagnostics = "the answer declares no action";
    return out;
  }
  if (!options.fs || options.root.empty()) {
    out.diagnostics = "the llm proposer needs the input file to check answers";
    return out;
  }
  // The input with the answered actions' declarations replaced by the answer.
  SourceMap sources;
  DiagnosticSink diags;
  CheckOptions check_options;
  check_options.import_paths = options.import_paths;
  CheckResult original = Check(options.root, *options.fs, sources, check_options, diags);
  if (original.files.empty()) {
    out.diagnostics = "the input does not load";
    return out;
  }
  const std::string& text = sources.file(original.files[0].file).text();
  std::vector<emit::SourceEdit> edits;
  for (const ast::TopLevel& top : original.files[0].decls)
    if (const auto* a = std::get_if<ast::ActionDecl>(&top.decl))
      if (named.count(a->name.text)) edits.push_back({a->span, ""});
  std::string patched = emit::EditSource(text, edits);
  const std::size_t first_line = static_cast<std::size_t>(std::count(patched.begin(), patched.end(), '\n')) + 2;
  patched += "\n" + code + "\n";

  OverlayFileSystem overlay(options.fs);
  overlay.set(options.root, patched);
  SourceMap answer_sources;
  DiagnosticSink answer_diags;
  CheckResult checked = Check(options.root, overlay, answer_sources, check_options, answer_diags);
  std::ostringstream problems;
  for (const Diagnostic& d : answer_diags.diagnostics()) {
    if (d.severity != Severity::Error) continue;
    LineCol at = d.span.valid() ? answer_sources.file(d.span.file).lineCol(d.span.begin) : LineCol{};
    long line = static_cast<long>(at.line) - static_cast<long>(first_line) + 1;
    problems << (line > 0 ? "line " + std::to_string(line) + " of your answer" : "the input") << ": "
             << info(d.kind).code << ": " << d.message;
    if (!d.hint.empty()) problems << " (" << d.hint << ")";
    problems << "\n";
  }
  if (!checked.domain) {
    out.diagnostics = problems.str().empty() ? "the answer does not check" : problems.str();
    return out;
  }
  // Each answered action, in the engine's terms (same parameters, predicates by name).
  for (const model::ActionSchema& a : checked.domain->actions) {
    const std::string name = checked.domain->nameOf(a.name);
    if (!named.count(name)) continue;
    std::optional<std::uint32_t> schema;
    for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i)
      if (ctx.schemas[i].schema.name(ctx.domain) == name) schema = i;
    if (!schema) {
      problems << "there is no action " << name << " to write; write only the actions asked for\n";
      continue;
    }
    const model::ActionSchema& ours = ctx.schemas[*schema].schema.decl;
    bool same = a.params.size() == ours.params.size();
    for (std::size_t k = 0; same && k < a.params.size(); ++k)
      same = checked.domain->nameOf(a.params[k].name) == ctx.domain.nameOf(ours.params[k].name);
    if (!same) {
      problems << name << " must keep its parameters: " << signature(ctx.domain, ours) << "\n";
      continue;
    }
    if (a.pre.hole || a.add.hole || a.del.hole) {
      problems << name << " still has a hole `?`\n";
      continue;
    }
    auto convert = [&](const std::vector<Literal>& lits) {
      std::vector<Literal> converted;
      for (Literal l : lits) {
        l.predicate = *ctx.domain.findPredicate(checked.domain->nameOf(checked.domain->predicates[l.predicate].name));
        for (Term& t : l.args)
          if (t.kind == Term::Kind::Constant)
            t.constant = ctx.domain.symbols.find(checked.domain->nameOf(t.constant));
        l.span = {};
        converted.push_back(l);
      }
      return converted;
    };
    ActionModel m{convert(a.pre.literals), convert(a.add.literals), convert(a.del.literals)};
    canonicalize(m);
    out.models[*schema] = m;
  }
  out.diagnostics = problems.str();
  return out;
}

namespace {

class LlmProposer : public ModelProposer {
 public:
  explicit LlmProposer(const LlmOptions& options) : options_(options), client_(options) {}
  std::string name() const override { return "llm"; }

  std::size_t propose(GroundingContext& ctx, const PlanCheck* check) override {
    std::vector<std::uint32_t> targets;
    for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i) {
      const SchemaState& s = ctx.schemas[i];
      if (!s.infeasible && !s.candidate && !s.verified) targets.push_back(i);
    }
    if (targets.empty() && check && !check->failed.empty())
      for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i)
        if (!ctx.schemas[i].infeasible && !ctx.schemas[i].candidate) targets.push_back(i);
    if (targets.empty()) return 0;
    std::vector<ChatMessage> messages{{"system", kLlmSystemPrompt},
                                      {"user", proposalPrompt(ctx, check, targets)}};
    std::optional<CheckedAnswer> answer = ask(ctx, messages);
    if (!answer) return 0;
    std::size_t proposed = 0;
    for (auto& [schema, model] : answer->models) proposed += ctx.propose(schema, model, "llm");
    return proposed;
  }

  RefinementProposal refine(GroundingContext& ctx, std::uint32_t schema, const ActionModel& model,
                            const VerificationOutcome& outcome) override {
    std::vector<ChatMessage> messages{{"system", kLlmSystemPrompt},
                                      {"user", refinementPrompt(ctx, schema, model, outcome)}};
    std::optional<CheckedAnswer> answer = ask(ctx, messages);
    if (answer && answer->models.count(schema) && answer->models[schema] != model) {
      RefinementProposal out;
      out.model = answer->models[schema];
      const std::string name = ctx.schemas[schema].schema.name(ctx.domain);
      out.changes.push_back({name, "rewritten by the llm", ctx.text(schema, *out.model),
                             "no policy matched the previous model (" + outcome.why + ")",
                             ctx.cycle});
      return out;
    }
    // The model gave nothing usable: the evidence-based refiner tries.
    return ground::refine(ctx, schema, model, outcome);
  }

 private:
  // Asks, and asks again with the diagnostics while the answer does not check.
  std::optional<CheckedAnswer> ask(GroundingContext& ctx, std::vector<ChatMessage> messages) {
    for (int attempt = 0; attempt <= options_.max_retries; ++attempt) {
      std::string error;
      std::optional<std::string> reply = client_.complete(messages, &error);
      ctx.trace("llm request " + std::to_string(client_.requests()) +
                (reply ? ": answered" : ": failed: " + error));
      if (!reply) {
        ctx.notes.push_back("llm: " + error);
        return std::nullopt;
      }
      CheckedAnswer checked = checkAnswer(ctx, options_, *reply);
      if (checked.diagnostics.empty() && !checked.models.empty()) return checked;
      ctx.trace("llm answer does not check:\n" + checked.diagnostics);
      messages.push_back({"assistant", *reply});
      messages.push_back({"user", "That does not check:\n" + checked.diagnostics +
                                      "Answer again with the corrected declarations only."});
    }
    ctx.notes.push_back("llm: no answer checked after " + std::to_string(options_.max_retries + 1) +
                        " attempts");
    return std::nullopt;
  }

  LlmOptions options_;
  ChatClient client_;
};

}  // namespace

std::unique_ptr<ModelProposer> makeLlmProposer(const LlmOptions& options) {
  return std::make_unique<LlmProposer>(options);
}

}  // namespace btgc::ground
