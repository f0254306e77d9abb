#include "runtime/bt/xml_tree.h"

#include <algorithm>

#include "runtime/sim/xml_scan.h"

namespace btgc::bt {

namespace {

using sim::xml::Element;

struct Reader {
  FileId file;
  const SourceFile& source;
  const model::Domain& domain;
  const model::TaskSet& set;
  DiagnosticSink& diags;
  bool failed = false;

  Span spanOf(const Element& e) const { return Span{file, e.begin, e.end}; }
  Span spanOf(const sim::xml::Attribute& a) const { return Span{file, a.value_begin, a.value_end}; }

  Diagnostic& error(DiagnosticKind kind, Span span, std::vector<std::string> args) {
    failed = true;
    return diags.report(kind, span, std::move(args));
  }

  std::optional<model::BtNode> node(const Element& e) {
    using Kind = model::BtNode::Kind;
    static const std::pair<const char*, Kind> kControls[] = {
        {"Sequence", Kind::Sequence},
        {"Fallback", Kind::Fallback},
        {"ReactiveSequence", Kind::ReactiveSequence},
        {"ReactiveFallback", Kind::ReactiveFallback}};
    for (const auto& [name, kind] : kControls) {
      if (e.name != name) continue;
      model::BtNode control;
      control.kind = kind;
      for (const auto& child : e.children) {
        if (std::optional<model::BtNode> c = node(*child))
          control.children.push_back(std::move(*c));
      }
      return control;
    }
    if (e.name == "Inverter") {
      if (e.children.size() != 1) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(e),
              {"Inverter", "needs exactly one child, a condition"});
        return std::nullopt;
      }
      std::optional<model::BtNode> child = node(*e.children[0]);
      if (!child) return std::nullopt;
      if (child->kind != Kind::Condition) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(e),
              {"Inverter", "can only negate a condition"});
        return std::nullopt;
      }
      child->negated = !child->negated;
      return child;
    }
    // A leaf: explicit <Action ID="Pick"/> / <Condition ID="On"/>, or compact <Pick/>.
    std::string id = e.name;
    bool want_action = false, want_condition = false;
    if (e.name == "Action" || e.name == "Condition") {
      const sim::xml::Attribute* attr = e.attribute("ID");
      if (!attr) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(e), {e.name, "needs an ID attribute"});
        return std::nullopt;
      }
      id = attr->value;
      want_action = e.name == "Action";
      want_condition = !want_action;
    }
    model::BtNode leaf;
    const std::vector<model::Parameter>* params = nullptr;
    if (std::optional<model::PredicateId> p = domain.findPredicate(id); p && !want_action) {
      leaf.kind = Kind::Condition;
      leaf.id = *p;
      params = &domain.predicates[*p].params;
    } else if (std::optional<model::ActionId> a = domain.findAction(id); a && !want_condition) {
      leaf.kind = Kind::Action;
      leaf.id = *a;
      params = &domain.actions[*a].params;
    } else {
      error(DiagnosticKind::UnknownTreeNode, spanOf(e), {id});
      return std::nullopt;
    }
    if (!e.children.empty()) {
      error(DiagnosticKind::TreeNodeArgument, spanOf(e), {id, "a leaf cannot have children"});
      return std::nullopt;
    }
    if (!bindPorts(e, id, *params, leaf)) return std::nullopt;
    return leaf;
  }

  // Ports by parameter name; BT.CPP's own attributes (name, ID, _skipIf...) are not ports.
  bool bindPorts(const Element& e, const std::string& id,
                 const std::vector<model::Parameter>& params, model::BtNode& leaf) {
    bool ok = true;
    leaf.args.assign(params.size(), model::kNone);
    for (const sim::xml::Attribute& attr : e.attributes) {
      if (attr.name == "name" || attr.name == "ID" || attr.name.rfind('_', 0) == 0) continue;
      auto param = std::find_if(params.begin(), params.end(), [&](const model::Parameter& p) {
        return domain.nameOf(p.name) == attr.name;
      });
      if (param == params.end()) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(e), {id, "has no port '" + attr.name + "'"});
        ok = false;
        continue;
      }
      std::optional<model::ObjectIndex> object = set.findObject(domain.symbols.find(attr.value));
      if (!object) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(attr),
              {id, "'" + attr.value + "' is not an object of task set '" + domain.nameOf(set.name) +
                       "'"});
        ok = false;
        continue;
      }
      const model::TypeId type = set.objects[*object].type;
      const model::TypeId wanted = param->type.object_type;
      if (type < domain.types.size() && wanted < domain.types.size() &&
          !domain.isSubtype(type, wanted)) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(attr),
              {id, "port '" + attr.name + "' takes type '" +
                       domain.nameOf(domain.types[wanted].name) + "', and '" + attr.value +
                       "' is of type '" + domain.nameOf(domain.types[type].name) + "'"});
        ok = false;
        continue;
      }
      leaf.args[static_cast<std::size_t>(param - params.begin())] = *object;
    }
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (leaf.args[i] == model::kNone && ok) {
        error(DiagnosticKind::TreeNodeArgument, spanOf(e),
              {id, "port '" + domain.nameOf(params[i].name) + "' is missing"});
        ok = false;
      }
    }
    return ok;
  }
};

}  // namespace

std::optional<model::BehaviorTree> readTreeXml(FileId file, const SourceMap& sources,
                                               const model::Domain& domain, std::uint32_t task_set,
                                               std::uint32_t task, DiagnosticSink& diags) {
  const SourceFile& source = sources.file(file);
  const model::TaskSet& set = domain.task_sets.at(task_set);
  const std::string task_name = domain.nameOf(set.tasks.at(task).name);
  sim::xml::ScanResult scanned = sim::xml::scan(source.text());
  if (scanned.error) {
    diags.report(DiagnosticKind::TreeFileMalformed,
                 Span{file, scanned.error->offset, scanned.error->offset},
                 {source.path(), scanned.error->message});
    return std::nullopt;
  }
  const Element& root = *scanned.root;
  if (root.name != "root") {
    diags.report(DiagnosticKind::TreeFileMalformed, Span{file, root.begin, root.end},
                 {source.path(), "the document element is <" + root.name + ">, not <root>"});
    return std::nullopt;
  }
  const std::vector<const Element*> trees = root.childrenNamed("BehaviorTree");
  const Element* chosen = nullptr;
  const sim::xml::Attribute* main = root.attribute("main_tree_to_execute");
  for (const std::string& want : {task_name, main ? main->value : std::string()}) {
    for (const Element* t : trees) {
      const sim::xml::Attribute* id = t->attribute("ID");
      if (!chosen && id && !want.empty() && id->value == want) chosen = t;
    }
  }
  if (!chosen && trees.size() == 1) chosen = trees[0];
  if (!chosen || chosen->children.size() != 1) {
    diags
        .report(DiagnosticKind::TreeNotFound, Span{file, root.begin, root.end},
                {source.path(), task_name})
        .hint = chosen ? "a <BehaviorTree> holds exactly one root node"
                       : "add <BehaviorTree ID=\"" + task_name + "\"> or main_tree_to_execute";
    return std::nullopt;
  }
  Reader reader{file, source, domain, set, diags};
  std::optional<model::BtNode> tree_root = reader.node(*chosen->children[0]);
  if (!tree_root || reader.failed) return std::nullopt;
  model::BehaviorTree tree;
  tree.task_set = task_set;
  tree.task = task;
  tree.root = std::move(*tree_root);
  return tree;
}

}  // namespace btgc::bt
