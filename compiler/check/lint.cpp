// Lint(): W001–W010 (see lint.h for where each is found and how suppression works).
#include "compiler/check/lint.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

#include "compiler/base/edit_distance.h"
#include "compiler/check/lint_reachability.h"

namespace btgc {

using namespace model;

namespace {

// Reports a warning unless it is allowed globally or by a `// btg-allow` comment on its line or
// the line before.
class LintReporter {
 public:
  LintReporter(const std::vector<ast::File>& files, const LintOptions& options, DiagnosticSink& sink)
      : options_(options), sink_(sink) {
    if (!options.sources) return;
    for (const ast::File& f : files)
      for (const ast::Suppression& s : f.suppressions) {
        if (!s.span.valid() || s.span.file >= options.sources->size()) continue;
        std::uint32_t line = options.sources->file(s.span.file).lineCol(s.span.begin).line;
        for (const std::string& code : s.codes)
          if (auto kind = kindFromCode(code)) {
            suppressed_.insert({s.span.file, line, *kind});
            suppressed_.insert({s.span.file, line + 1, *kind});
          }
      }
  }

  // nullptr when suppressed.
  Diagnostic* report(DiagnosticKind kind, Span span, std::vector<std::string> args) {
    if (options_.allowed.count(kind)) return nullptr;
    if (options_.sources && span.valid() && span.file < options_.sources->size()) {
      std::uint32_t line = options_.sources->file(span.file).lineCol(span.begin).line;
      if (suppressed_.count({span.file, line, kind})) return nullptr;
    }
    return &sink_.report(kind, span, std::move(args));
  }

 private:
  const LintOptions& options_;
  DiagnosticSink& sink_;
  std::set<std::tuple<FileId, std::uint32_t, DiagnosticKind>> suppressed_;
};

class Linter {
 public:
  Linter(const Domain& d, const std::vector<ast::File>& files, const SourceMap* sources,
         LintReporter& out)
      : d_(d), root_(files.empty() ? kNoFile : files.front().file), sources_(sources), out_(out),
        reach_(d) {}

  void run() {
    for (const ActionSchema& a : d_.actions) {
      addDeleteOverlap(a);
      unreachablePreconditions(a);
      deletesNotRequired(a);
    }
    goalsNeverAdded();
    unusedPredicates();
    unusedPolicies();
    duplicateActions();
    for (const PolicyTemplate& p : d_.policies) {
      for (const PolicyStep& s : p.steps)
        for (const PolicyExpr& e : s.args) unknownKeypoints(p, e);
      emptyRanges(p);
    }
    bareNumbers();
  }

 private:
  const std::string& name(Symbol s) const { return d_.nameOf(s); }

  void addDeleteOverlap(const ActionSchema& a) {
    for (const Literal& add : a.add.literals)
      for (const Literal& del : a.del.literals)
        if (model::sameAtomPattern(add, del))
          if (Diagnostic* w = out_.report(DiagnosticKind::AddDeleteOverlap, add.span,
                                          {d_.toString(add, a), name(a.name)})) {
            w->notes.push_back({del.span, "deleted here"});
            w->hint = "an atom an action both adds and deletes ends up added; keep one of them";
          }
  }

  void unreachablePreconditions(const ActionSchema& a) {
    if (reach_.anyAddIsHole()) return;  // a hole may add anything
    for (const Literal& pre : a.pre.literals) {
      if (pre.negated || reach_.reachable(a, pre)) continue;
      if (Diagnostic* w = out_.report(DiagnosticKind::UnreachablePrecondition, pre.span,
                                      {d_.toString(pre, a), name(a.name)}))
        w->hint = "add it to some action's add: list or to a task set's init, or drop it";
    }
  }

  void deletesNotRequired(const ActionSchema& a) {
    if (a.pre.hole || a.del.hole) return;
    for (const Literal& del : a.del.literals) {
      bool required = std::any_of(a.pre.literals.begin(), a.pre.literals.end(), [&](const Literal& p) {
        if (p.negated || p.predicate != del.predicate || p.args.size() != del.args.size()) return false;
        for (std::size_t i = 0; i < p.args.size(); ++i) {
          const Term &x = del.args[i], &y = p.args[i];
          if (x.kind == Term::Kind::Wildcard) continue;
          if (x.kind != y.kind || (x.kind == Term::Kind::Param && x.param != y.param) ||
              (x.kind == Term::Kind::Constant && x.constant != y.constant))
            return false;
        }
        return true;
      });
      if (required) continue;
      if (Diagnostic* w = out_.report(DiagnosticKind::DeleteNotRequired, del.span,
                                      {d_.toString(del, a), name(a.name)}))
        w->hint = "the delete may be stale: require it in pre:, or drop it from del:";
    }
  }

  void goalsNeverAdded() {
    if (reach_.anyAddIsHole()) return;
    for (const TaskSet& set : d_.task_sets)
      for (const Task& task : set.tasks)
        for (const GroundLiteral& goal : task.goal) {
          if (goal.negated || reach_.holdsInitially(set, goal) || reach_.addable(set, goal)) continue;
          if (Diagnostic* w = out_.report(DiagnosticKind::GoalNeverAdded, goal.span,
                                          {d_.toString(goal, set), name(task.name)}))
            w->hint = "the task cannot be solved with these action models";
        }
  }

  void unusedPredicates() {
    std::vector<bool> used(d_.predicates.size(), false);
    auto mark = [&](PredicateId p) { if (p < used.size()) used[p] = true; };
    for (const ActionSchema& a : d_.actions)
      for (const LiteralSet* set : {&a.pre, &a.add, &a.del})
        for (const Literal& l : set->literals) mark(l.predicate);
    for (const TaskSet& s : d_.task_sets) {
      for (const GroundLiteral& l : s.init) mark(l.predicate);
      for (const Task& t : s.tasks)
        for (const GroundLiteral& l : t.goal) mark(l.predicate);
    }
    for (std::size_t i = 0; i < d_.predicates.size(); ++i) {
      const Predicate& p = d_.predicates[i];
      if (used[i] || p.span.file != root_) continue;
      if (Diagnostic* w = out_.report(DiagnosticKind::UnusedPredicate, p.span, {name(p.name)})) {
        w->unnecessary = true;
        w->hint = "no action, init or goal mentions it; remove it or use it";
      }
    }
  }

  void unusedPolicies() {
    std::vector<bool> used(d_.policies.size(), false);
    for (const ActionSchema& a : d_.actions)
      for (PolicyId p : a.policies)
        if (p < used.size()) used[p] = true;
    for (std::size_t i = 0; i < d_.policies.size(); ++i) {
      const PolicyTemplate& p = d_.policies[i];
      if (used[i] || p.span.file != root_) continue;
      if (Diagnostic* w = out_.report(DiagnosticKind::UnusedPolicy, p.span, {name(p.name)})) {
        w->unnecessary = true;
        w->hint = "list it in an action's policy: clause, or remove it";
      }
    }
  }

  // Literal sets as sorted keys, with B's parameters renamed by `rename` (B index -> A index).
  using Key = std::tuple<PredicateId, bool, std::vector<std::pair<int, std::uint32_t>>>;
  static std::vector<Key> keys(const LiteralSet& set, const std::vector<std::uint32_t>& rename) {
    std::vector<Key> out;
    for (const Literal& l : set.literals) {
      std::vector<std::pair<int, std::uint32_t>> args;
      for (const Term& t : l.args)
        args.emplace_back(static_cast<int>(t.kind), t.kind == Term::Kind::Param ? rename[t.param]
                                                    : t.kind == Term::Kind::Constant ? t.constant.id
                                                                                     : 0u);
      out.emplace_back(l.predicate, l.negated, std::move(args));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  bool sameModel(const ActionSchema& a, const ActionSchema& b) const {
    std::size_t n = a.params.size();
    if (b.params.size() != n) return false;
    std::vector<std::uint32_t> identity(n);
    std::iota(identity.begin(), identity.end(), 0u);
    auto pre = keys(a.pre, identity), add = keys(a.add, identity), del = keys(a.del, identity);
    std::vector<std::uint32_t> rename = identity;
    do {  // every renaming of b's parameters onto a's; positional only for long lists
      bool types_match = true;
      for (std::size_t k = 0; k < n && types_match; ++k) {
        const ParamType &x = a.params[rename[k]].type, &y = b.params[k].type;
        types_match = x.is_object == y.is_object && x.object_type == y.object_type;
      }
      if (types_match && keys(b.pre, rename) == pre && keys(b.add, rename) == add &&
          keys(b.del, rename) == del)
        return true;
    } while (n <= 6 && std::next_permutation(rename.begin(), rename.end()));
    return false;
  }

  // What two actions with the same model share under any renaming of parameters: the parameter
  // types and, per clause, the literals with their parameters left anonymous (both as multisets,
  // sorted). Only actions with equal signatures can be duplicates, so W007 compares only those.
  static std::vector<std::uint32_t> renamingFreeSignature(const ActionSchema& a) {
    std::vector<std::uint32_t> out;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> types;
    for (const Parameter& p : a.params) types.emplace_back(p.type.is_object, p.type.object_type);
    std::sort(types.begin(), types.end());
    out.push_back(static_cast<std::uint32_t>(types.size()));
    for (const auto& [is_object, type] : types) out.insert(out.end(), {is_object, type});
    for (const LiteralSet* set : {&a.pre, &a.add, &a.del}) {
      std::vector<std::vector<std::uint32_t>> literals;
      for (const Literal& l : set->literals) {
        std::vector<std::uint32_t> literal{l.predicate, l.negated,
                                           static_cast<std::uint32_t>(l.args.size())};
        for (const Term& t : l.args)
          literal.insert(literal.end(), {static_cast<std::uint32_t>(t.kind),
                                         t.kind == Term::Kind::Constant ? t.constant.id : 0u});
        literals.push_back(std::move(literal));
      }
      std::sort(literals.begin(), literals.end());
      out.push_back(static_cast<std::uint32_t>(literals.size()));
      for (const auto& literal : literals) out.insert(out.end(), literal.begin(), literal.end());
    }
    return out;
  }

  void duplicateActions() {
    auto hasHole = [](const ActionSchema& a) { return a.pre.hole || a.add.hole || a.del.hole; };
    // Earlier actions without holes by signature, in declaration order: the first earlier action
    // with the same model is found as before, in O(actions) when signatures differ.
    std::map<std::vector<std::uint32_t>, std::vector<std::size_t>> earlier_by_signature;
    for (std::size_t j = 0; j < d_.actions.size(); ++j) {
      if (hasHole(d_.actions[j])) continue;  // holes will be filled differently
      std::vector<std::size_t>& earlier = earlier_by_signature[renamingFreeSignature(d_.actions[j])];
      for (std::size_t i : earlier) {
        if (!sameModel(d_.actions[i], d_.actions[j])) continue;
        const ActionSchema &first = d_.actions[i], &again = d_.actions[j];
        if (Diagnostic* w = out_.report(DiagnosticKind::DuplicateAction, again.span,
                                        {name(again.name), name(first.name)})) {
          w->notes.push_back({first.span, "'" + name(first.name) + "' is declared here"});
          w->hint = "merge them: list both policies in one action's policy: clause";
        }
        break;
      }
      earlier.push_back(j);
    }
  }

  void unknownKeypoints(const PolicyTemplate& p, const PolicyExpr& e) {
    for (const PolicyExpr& a : e.args) unknownKeypoints(p, a);
    if (e.kind != PolicyExpr::Kind::Keypoint || e.index >= p.params.size()) return;
    TypeId type = p.params[e.index].type.object_type;
    if (keypointPossible(type, e.keypoint)) return;
    Diagnostic* w = out_.report(DiagnosticKind::UnknownKeypoint, e.span,
                                {name(e.keypoint), d_.nameOf(d_.types[type].name)});
    if (!w) return;
    std::vector<std::string> known;
    for (TypeId t = type; t < d_.types.size(); t = d_.types[t].parent)
      for (Symbol k : d_.types[t].keypoints) known.push_back(name(k));
    const std::string& written = name(e.keypoint);
    if (auto s = closestName(written, known)) {
      Span at{e.span.file, e.span.end - static_cast<std::uint32_t>(written.size()), e.span.end};
      w->hint = "did you mean '" + *s + "'?";
      w->fixes.push_back({at, *s, "replace with '" + *s + "'"});
    } else {
      w->hint = "declare it on the type (`keypoints(" + written + ")`) or on the scene bodies "
                "(`keypoint " + written + " = (x, y, z)`)";
    }
  }

  // Whether an object bound to a parameter of type `type` may have keypoint `k`: the type or an
  // ancestor declares it, or a subtype does, or a scene declares it on a body of such a type
  // (the template is then written for those objects).
  bool keypointPossible(TypeId type, Symbol k) const {
    if (type >= d_.types.size()) return true;
    for (TypeId t = 0; t < d_.types.size(); ++t)
      if (d_.isSubtype(t, type) && d_.hasKeypoint(t, k)) return true;
    if (d_.hasKeypoint(type, k)) return true;
    for (const Scene& s : d_.scenes)
      for (const SceneBody& b : s.bodies)
        if (d_.isSubtype(b.type, type))
          for (const auto& [name, offset] : b.keypoints)
            if (name == k) return true;
    return false;
  }

  void emptyRanges(const PolicyTemplate& p) {
    for (const HyperParam& h : p.hyperparams) {
      if (!h.range || h.range->first <= h.range->second) continue;
      if (Diagnostic* w = out_.report(
              DiagnosticKind::EmptyRange, h.span,
              {name(h.name), "[" + formatQuantity(h.range->first, h.kind) + ", " +
                                 formatQuantity(h.range->second, h.kind) + "]"}))
        w->hint = "the lower bound comes first: [lo, hi]";
    }
  }

  void bareNumbers() {
    for (const BareNumber& b : d_.bare_numbers) {
      // The fix keeps the number as written and adds the SI unit it is read in.
      std::string meant = formatQuantity(b.value, b.expected);
      if (sources_ && b.span.valid() && b.span.file < sources_->size()) {
        const std::string& text = sources_->file(b.span.file).text();
        if (b.span.end <= text.size())
          meant = text.substr(b.span.begin, b.span.end - b.span.begin) +
                  siUnit(b.expected);
      }
      if (Diagnostic* w = out_.report(DiagnosticKind::BareNumber, b.span,
                                      {valueKindName(b.expected), meant})) {
        w->hint = "a bare number is read in SI units (m, rad, kg, s)";
        w->fixes.push_back({b.span, meant, "write " + meant});
      }
    }
  }

  const Domain& d_;
  FileId root_;
  const SourceMap* sources_;
  LintReporter& out_;
  lint::Reachability reach_;
};

}  // namespace

void Lint(const Domain& domain, const std::vector<ast::File>& files, const LintOptions& options,
          DiagnosticSink& diagnostics) {
  LintReporter reporter(files, options, diagnostics);
  Linter(domain, files, options.sources, reporter).run();
}

}  // namespace btgc
