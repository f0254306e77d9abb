// Pass 2: the vocabulary. Types (parents, keypoints, inheritance cycles), senses, primitives and
// predicates with their sense bindings.
#include <algorithm>

#include "compiler/check/check_context.h"

namespace btgc::check {

using model::TypeId;

namespace {

// Finds inheritance cycles, reports each once (at the first of its types in declaration order)
// and cuts it, so that everything after this pass can rely on parent chains ending at `object`.
void breakInheritanceCycles(CheckContext& ctx) {
  auto& types = ctx.domain.types;
  enum class Mark : std::uint8_t { Unvisited, OnPath, Done };
  std::vector<Mark> mark(types.size(), Mark::Unvisited);
  for (const DeclaredType& start : ctx.types) {
    std::vector<TypeId> path;
    TypeId t = start.index;
    while (t < types.size() && mark[t] == Mark::Unvisited) {
      mark[t] = Mark::OnPath;
      path.push_back(t);
      t = types[t].parent;
    }
    if (t < types.size() && mark[t] == Mark::OnPath) {
      auto first = std::find(path.begin(), path.end(), t);
      std::vector<TypeId> cycle(first, path.end());
      // Report at the type of the cycle declared first, so the message does not depend on
      // where the walk happened to enter it.
      auto reported = std::min_element(cycle.begin(), cycle.end());
      std::rotate(cycle.begin(), reported, cycle.end());
      std::string chain;
      for (TypeId c : cycle) chain += ctx.typeName(c) + " -> ";
      chain += ctx.typeName(cycle.front());
      Span at = types[cycle.front()].span;
      for (const DeclaredType& d : ctx.types)
        if (d.index == cycle.front() && d.decl->parent) at = d.decl->parent->span;
      ctx.diags.report(DiagnosticKind::InheritanceCycle, at, {ctx.typeName(cycle.front()), chain})
          .hint = "a type's parent chain must end at 'object'";
      for (TypeId c : cycle) {
        types[c].parent = 0;
        ctx.broken_type[c] = true;
      }
    }
    for (TypeId p : path) mark[p] = Mark::Done;
  }
}

}  // namespace

void checkTypes(CheckContext& ctx) {
  auto& types = ctx.domain.types;
  ctx.broken_type.assign(types.size(), false);
  // `type a, b : p keypoints(k);` declares several types from one declaration: it is checked
  // once, and its parent and keypoints are copied to each.
  const ast::TypeDecl* checked = nullptr;
  model::Type shared;
  bool shared_broken = false;
  for (const DeclaredType& d : ctx.types) {
    if (d.decl != checked) {
      checked = d.decl;
      UnknownNames unknown(ctx.diags);
      shared = model::Type{};
      shared.parent = 0;
      shared_broken = false;
      if (d.decl->parent) {
        TypeId parent = ctx.resolveObjectType(*d.decl->parent, unknown);
        if (parent == kErrorType) shared_broken = true;
        else shared.parent = parent;
      }
      const auto& keypoints = d.decl->keypoints;
      for (std::size_t i = 0; i < keypoints.size(); ++i) {
        bool repeated = false;
        for (std::size_t j = 0; j < i && !repeated; ++j)
          if (keypoints[j].text == keypoints[i].text) {
            ctx.reportDuplicate("keypoint", keypoints[i], keypoints[j].span);
            repeated = true;
          }
        if (!repeated) shared.keypoints.push_back(ctx.intern(keypoints[i].text));
      }
    }
    types[d.index].parent = shared.parent;
    types[d.index].keypoints = shared.keypoints;
    ctx.broken_type[d.index] = shared_broken;
  }
  breakInheritanceCycles(ctx);
  // A type below a broken one is broken too: where it really sits is unknown.
  for (TypeId t = 0; t < types.size(); ++t) {
    for (TypeId a = types[t].parent, steps = 0; a < types.size() && steps < types.size();
         a = types[a].parent, ++steps)
      if (ctx.broken_type[a]) ctx.broken_type[t] = true;
  }
}

namespace {

void checkSenseBinding(CheckContext& ctx, const ast::PredicateDecl& decl,
                       model::Predicate& predicate, UnknownNames& unknown) {
  const ast::SenseBinding& b = *decl.sense;
  auto sense_id = ctx.find(b.sense.text, DeclKind::Sense);
  if (!sense_id) {
    unknown.add(DiagnosticKind::UnknownSense, b.sense, ctx.namesOf(DeclKind::Sense), {},
                ctx.otherKindHint(b.sense.text, DeclKind::Sense));
    return;
  }
  const model::Sense& sense = ctx.domain.senses[*sense_id];
  model::SenseBinding binding;
  binding.sense = *sense_id;
  bool ok = true;
  if (b.args.size() != sense.params.size()) {
    ctx.diags.report(DiagnosticKind::ArityMismatch, b.span,
                     {"sense", b.sense.text, std::to_string(sense.params.size()),
                      std::to_string(b.args.size())})
        .notes.push_back({sense.span, "declared here"});
    ok = false;
  }
  std::vector<std::string> param_names;
  for (const ast::Param& p : decl.params) param_names.push_back(p.name.text);
  for (std::size_t i = 0; i < b.args.size(); ++i) {
    auto it = std::find(param_names.begin(), param_names.end(), b.args[i].text);
    if (it == param_names.end()) {
      unknown.add(DiagnosticKind::UnknownVariable, b.args[i], param_names,
                  {b.args[i].text, "predicate '" + decl.name.text + "'"},
                  "a sense binding passes the predicate's own parameters");
      ok = false;
      continue;
    }
    auto index = static_cast<std::uint32_t>(it - param_names.begin());
    binding.args.push_back(index);
    if (i >= sense.params.size()) continue;
    const model::ParamType& given = predicate.params[index].type;
    const model::ParamType& wanted = sense.params[i].type;
    if (!ctx.compatible(given.object_type, wanted.object_type)) {
      ctx.diags.report(DiagnosticKind::TypeMismatch, b.args[i].span,
                       {b.args[i].text, ctx.paramTypeName(given), "sense '" + b.sense.text + "'",
                        ctx.paramTypeName(wanted)})
          .notes.push_back({sense.params[i].span, "parameter declared here"});
      ok = false;
    }
  }
  if (ok) predicate.sense = binding;
}

}  // namespace

void checkSensesPrimitivesPredicates(CheckContext& ctx) {
  for (const auto& [decl, index] : ctx.senses) {
    UnknownNames unknown(ctx.diags);
    ctx.domain.senses[index].params = ctx.resolveParams(decl->params, false, unknown);
  }
  for (const auto& [decl, index] : ctx.primitives) {
    UnknownNames unknown(ctx.diags);
    model::Primitive& primitive = ctx.domain.primitives[index];
    primitive.params = ctx.resolveParams(decl->params, true, unknown);
    if (!decl->result) continue;
    if (auto kind = valueKindFromName(decl->result->text)) {
      primitive.result = *kind;
    } else if (ctx.find(decl->result->text, DeclKind::Type) || decl->result->text == "object") {
      ctx.diags.report(DiagnosticKind::InvalidValueKind, decl->result->span,
                       {decl->result->text, "the result of primitive '" + decl->name.text + "'"})
          .hint = "a primitive returns a value: scalar, length, angle, mass, duration, point "
                  "or string";
    } else {
      unknown.add(DiagnosticKind::UnknownType, *decl->result, valueKindNames());
    }
  }
  // Senses are resolved first: a binding checks its arguments against the sense's parameters.
  for (const auto& [decl, index] : ctx.predicates) {
    UnknownNames unknown(ctx.diags);
    model::Predicate& predicate = ctx.domain.predicates[index];
    predicate.params = ctx.resolveParams(decl->params, false, unknown);
    if (decl->sense) checkSenseBinding(ctx, *decl, predicate, unknown);
  }
}

}  // namespace btgc::check
