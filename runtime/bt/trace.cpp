#include "runtime/bt/trace.h"

#include <nlohmann/json.hpp>
#include <ostream>

namespace btgc::bt {

using Json = nlohmann::ordered_json;  // fields in the documented order

void TraceRecorder::onTick(const RunContext& run, const TickRecord& record) {
  const Tree& tree = run.tree();
  if (!wrote_header_) {
    Json nodes = Json::array();
    for (NodeIndex i = 0; i < tree.size(); ++i) {
      Json node{{"id", i}, {"kind", kindName(tree.kind(i))}, {"label", tree.label(i)}};
      node["parent"] = tree.parent(i) == model::kNone ? Json(nullptr) : Json(tree.parent(i));
      nodes.push_back(std::move(node));
    }
    out_ << Json{{"trace", "btgc"}, {"version", 1}, {"nodes", std::move(nodes)}}.dump() << '\n';
    wrote_header_ = true;
  }
  Json changes = Json::array();
  for (const StatusChange& change : *record.changes) {
    Json entry{change.node, statusName(change.from), statusName(change.to)};
    if (!change.reason.empty()) entry.push_back(change.reason);
    changes.push_back(std::move(entry));
  }
  Json line{{"tick", record.tick},
            {"time", record.time},
            {"root", statusName(record.root)},
            {"changes", std::move(changes)}};
  run.backend().addTraceFields(line);
  out_ << line.dump() << '\n';
}

std::string compactChanges(const Tree& tree, const std::vector<StatusChange>& changes) {
  std::string out;
  for (const StatusChange& change : changes) {
    const bool halted = change.from == NodeStatus::Running && change.to == NodeStatus::Idle;
    if (change.to == NodeStatus::Idle && !halted) continue;  // a completed node being reset
    if (!out.empty()) out += ' ';
    if (!isLeaf(tree.kind(change.node))) {
      out += kindName(tree.kind(change.node));
      out += '#' + std::to_string(change.node);
    } else {
      out += tree.label(change.node);
    }
    out += ':';
    out += halted ? "HALTED" : statusName(change.to);
  }
  return out;
}

void CompactTrace::onTick(const RunContext& run, const TickRecord& record) {
  text_ += std::to_string(record.tick) + ": " + compactChanges(run.tree(), *record.changes) + '\n';
}

}  // namespace btgc::bt
