// The terminal form: one line per node, drawn with box characters.
//   ReactiveFallback
//   ├─ On(a, b)
//   └─ ReactiveSequence
//      ├─ Holding(panda, a)
//      └─ Stack(panda, a, b)
#include <set>
#include <sstream>

#include "compiler/emit/emit.h"
#include "compiler/emit/leaf_text.h"

namespace btgc::emit {

namespace {

void line(std::ostringstream& out, const model::Domain& d, const model::TaskSet& set,
          const model::BtNode& n, const std::string& prefix, const std::string& child_prefix) {
  using Kind = model::BtNode::Kind;
  out << prefix;
  if (n.kind == Kind::Condition || n.kind == Kind::Action) {
    out << leafText(d, set, n) << "\n";
    return;
  }
  out << kindName(n.kind);
  if (n.children.empty()) out << " (true)";
  out << "\n";
  for (std::size_t i = 0; i < n.children.size(); ++i) {
    bool last = i + 1 == n.children.size();
    line(out, d, set, n.children[i], child_prefix + (last ? "└─ " : "├─ "),
         child_prefix + (last ? "   " : "│  "));
  }
}

}  // namespace

std::string Text(const model::Domain& domain, const model::TaskSet& set, const model::BtNode& root) {
  std::ostringstream out;
  line(out, domain, set, root, "", "");
  return out.str();
}

std::string Text(const model::Domain& domain, const std::vector<model::BehaviorTree>& trees) {
  std::set<std::uint32_t> sets;
  for (const model::BehaviorTree& t : trees) sets.insert(t.task_set);
  std::ostringstream out;
  for (std::size_t i = 0; i < trees.size(); ++i) {
    if (i) out << "\n";
    out << treeId(domain, trees[i], sets.size() > 1) << ":\n";
    out << Text(domain, taskSetOf(domain, trees[i]), trees[i].root);
  }
  return out.str();
}

}  // namespace btgc::emit
