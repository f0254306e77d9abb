// Graphviz DOT: control nodes as small boxes with the usual BT symbols (→ sequence, ? fallback,
// R for reactive), conditions as ellipses, actions as filled boxes.
#include <set>
#include <sstream>

#include "compiler/emit/emit.h"
#include "compiler/emit/leaf_text.h"

namespace btgc::emit {

namespace {

std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

class DotWriter {
 public:
  DotWriter(const model::Domain& domain, std::ostringstream& out) : d_(domain), out_(out) {}

  std::size_t node(const model::TaskSet& set, const model::BtNode& n, const std::string& pad) {
    using Kind = model::BtNode::Kind;
    std::size_t id = next_++;
    out_ << pad << "n" << id << " [";
    switch (n.kind) {
      case Kind::Sequence: out_ << "label=\"→\" shape=box"; break;
      case Kind::ReactiveSequence: out_ << "label=\"R→\" shape=box"; break;
      case Kind::Fallback: out_ << "label=\"?\" shape=box"; break;
      case Kind::ReactiveFallback: out_ << "label=\"R?\" shape=box"; break;
      case Kind::Condition: out_ << "label=" << quote(leafText(d_, set, n)) << " shape=ellipse"; break;
      case Kind::Action:
        out_ << "label=" << quote(leafText(d_, set, n))
             << " shape=box style=\"rounded,filled\" fillcolor=\"#dbe9f6\"";
        break;
    }
    if ((n.kind == Kind::Sequence || n.kind == Kind::ReactiveSequence) && n.children.empty())
      out_ << " xlabel=\"true\"";
    out_ << "];\n";
    for (const model::BtNode& child : n.children) {
      std::size_t c = node(set, child, pad);
      out_ << pad << "n" << id << " -> n" << c << ";\n";
    }
    return id;
  }

 private:
  const model::Domain& d_;
  std::ostringstream& out_;
  std::size_t next_ = 0;
};

}  // namespace

std::string Dot(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees) {
  std::set<std::uint32_t> sets;
  for (const model::BehaviorTree& t : trees) sets.insert(t.task_set);
  bool qualified = sets.size() > 1;
  std::ostringstream out;
  std::string title = trees.size() == 1 ? treeId(domain, trees[0], qualified) : domain.nameOf(domain.name);
  out << "digraph " << quote(title) << " {\n";
  out << "  node [fontname=\"Helvetica\" fontsize=11];\n";
  out << "  edge [arrowsize=0.6];\n";
  DotWriter writer(domain, out);
  for (std::size_t i = 0; i < trees.size(); ++i) {
    const model::BehaviorTree& t = trees[i];
    if (trees.size() == 1) {
      writer.node(taskSetOf(domain, t), t.root, "  ");
      continue;
    }
    out << "  subgraph cluster_" << i << " {\n";
    out << "    label=" << quote(treeId(domain, t, qualified)) << ";\n";
    writer.node(taskSetOf(domain, t), t.root, "    ");
    out << "  }\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace btgc::emit
