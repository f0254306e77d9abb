// Recording runs. TraceRecorder writes JSON lines (one header line describing the tree, then one
// line per tick: time, the status transitions of the tick, and the backend's fields such as joint
// values and object poses) for replays and plots. compactChanges() is the one-line form used by
// golden tests and timelines.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "runtime/bt/bt.h"

namespace btgc::bt {

// Trace format (docs/runtime.md, "Trace"):
//   {"trace":"btgc","version":1,"nodes":[{"id":0,"kind":"ReactiveFallback","label":...,
//     "parent":null},...]}
//   {"tick":1,"time":0.0,"root":"RUNNING","changes":[[3,"IDLE","RUNNING"],...], <backend fields>}
// A change is [node, from, to] or [node, from, to, reason] for an action's failure.
class TraceRecorder final : public TickObserver {
 public:
  explicit TraceRecorder(std::ostream& out) : out_(out) {}
  void onTick(const RunContext& run, const TickRecord& record) override;

 private:
  std::ostream& out_;
  bool wrote_header_ = false;
};

// "ReactiveSequence#1:RUNNING Clear(b):SUCCESS Pick(a):HALTED": the transitions of one tick
// without the resets of completed nodes to IDLE; RUNNING -> IDLE is shown as HALTED. Control nodes
// are named by kind and index, leaves by their label.
std::string compactChanges(const Tree& tree, const std::vector<StatusChange>& changes);

// Collects compactChanges() of every tick, one "tick: changes" line each (for golden tests).
class CompactTrace final : public TickObserver {
 public:
  void onTick(const RunContext& run, const TickRecord& record) override;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace btgc::bt
