// BehaviorTree.CPP v4 XML. Leaves use the compact form (<Pick r="panda" x="a"/>): in BT.CPP
// 4.10 the explicit <Action ID="Pick"/> form breaks ReactiveSequence, and the compact form is
// what Groot2 writes. <TreeNodesModel> lists every action and predicate of the domain with its
// input ports, so an editor can open, check and extend the trees.
#include <set>
#include <sstream>

#include "compiler/emit/emit.h"
#include "compiler/emit/leaf_text.h"

namespace btgc::emit {

namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

class XmlWriter {
 public:
  XmlWriter(const model::Domain& domain, std::ostringstream& out) : d_(domain), out_(out) {}

  void node(const model::TaskSet& set, const model::BtNode& n, int depth) {
    using Kind = model::BtNode::Kind;
    std::string pad(2 * depth, ' ');
    if (n.kind == Kind::Condition || n.kind == Kind::Action) {
      if (n.negated) {
        out_ << pad << "<Inverter>\n";
        leaf(set, n, depth + 1);
        out_ << pad << "</Inverter>\n";
      } else {
        leaf(set, n, depth);
      }
      return;
    }
    if (n.children.empty()) {  // an empty conjunction: trivially true
      out_ << pad << "<AlwaysSuccess/>\n";
      return;
    }
    out_ << pad << "<" << kindName(n.kind) << ">\n";
    for (const model::BtNode& child : n.children) node(set, child, depth + 1);
    out_ << pad << "</" << kindName(n.kind) << ">\n";
  }

 private:
  void leaf(const model::TaskSet& set, const model::BtNode& n, int depth) {
    const std::vector<model::Parameter>* params = nullptr;
    std::string name = "Unknown";
    if (n.kind == model::BtNode::Kind::Action && n.id < d_.actions.size()) {
      params = &d_.actions[n.id].params;
      name = d_.nameOf(d_.actions[n.id].name);
    } else if (n.kind == model::BtNode::Kind::Condition && n.id < d_.predicates.size()) {
      params = &d_.predicates[n.id].params;
      name = d_.nameOf(d_.predicates[n.id].name);
    }
    out_ << std::string(2 * depth, ' ') << "<" << escape(name);
    for (std::size_t i = 0; i < n.args.size(); ++i) {
      std::string port = params && i < params->size() ? portName(d_.nameOf((*params)[i].name))
                                                      : "arg" + std::to_string(i);
      out_ << " " << escape(port) << "=\"" << escape(objectName(d_, set, n.args[i])) << "\"";
    }
    out_ << "/>\n";
  }

  const model::Domain& d_;
  std::ostringstream& out_;
};

void declare(std::ostringstream& out, const char* kind, const model::Domain& d, Symbol name,
             const std::vector<model::Parameter>& params) {
  out << "    <" << kind << " ID=\"" << escape(d.nameOf(name)) << "\"";
  if (params.empty()) {
    out << "/>\n";
    return;
  }
  out << ">\n";
  for (const model::Parameter& p : params) {
    std::string type = p.type.is_object && p.type.object_type < d.types.size()
                           ? d.nameOf(d.types[p.type.object_type].name)
                           : "object";
    out << "      <input_port name=\"" << escape(portName(d.nameOf(p.name)))
        << "\" type=\"std::string\">" << escape(type) << "</input_port>\n";
  }
  out << "    </" << kind << ">\n";
}

}  // namespace

std::string portName(const std::string& parameter) {
  // BT.CPP rejects "name" and "ID" as port names and reserves names starting with '_'.
  if (parameter == "name" || parameter == "ID" || parameter.empty() || parameter[0] == '_')
    return "p" + parameter;
  return parameter;
}

std::string BtcppXml(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees) {
  std::set<std::uint32_t> sets;
  for (const model::BehaviorTree& t : trees) sets.insert(t.task_set);
  bool qualified = sets.size() > 1;
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<root BTCPP_format=\"4\"";
  if (!trees.empty())
    out << " main_tree_to_execute=\"" << escape(treeId(domain, trees[0], qualified)) << "\"";
  out << ">\n";
  XmlWriter writer(domain, out);
  for (const model::BehaviorTree& t : trees) {
    out << "  <BehaviorTree ID=\"" << escape(treeId(domain, t, qualified)) << "\">\n";
    writer.node(taskSetOf(domain, t), t.root, 2);
    out << "  </BehaviorTree>\n";
  }
  out << "  <TreeNodesModel>\n";
  for (const model::ActionSchema& a : domain.actions) declare(out, "Action", domain, a.name, a.params);
  for (const model::Predicate& p : domain.predicates)
    declare(out, "Condition", domain, p.name, p.params);
  out << "  </TreeNodesModel>\n";
  out << "</root>\n";
  return out.str();
}

}  // namespace btgc::emit
