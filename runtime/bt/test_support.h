// Test-only helpers: building trees tersely, a tiny named domain, and a scripted backend whose
// conditions and actions do exactly what a test says, tick by tick.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runtime/bt/bt.h"

namespace btgc::bt::testing {

using Kind = model::BtNode::Kind;

inline model::BtNode control(Kind kind, std::vector<model::BtNode> children) {
  model::BtNode node;
  node.kind = kind;
  node.children = std::move(children);
  return node;
}
inline model::BtNode seq(std::vector<model::BtNode> c) {
  return control(Kind::Sequence, std::move(c));
}
inline model::BtNode fb(std::vector<model::BtNode> c) {
  return control(Kind::Fallback, std::move(c));
}
inline model::BtNode rseq(std::vector<model::BtNode> c) {
  return control(Kind::ReactiveSequence, std::move(c));
}
inline model::BtNode rfb(std::vector<model::BtNode> c) {
  return control(Kind::ReactiveFallback, std::move(c));
}
inline model::BtNode leaf(Kind kind, std::uint32_t id, std::vector<model::ObjectIndex> args = {},
                          bool negated = false) {
  model::BtNode node;
  node.kind = kind;
  node.id = id;
  node.args = std::move(args);
  node.negated = negated;
  return node;
}
inline model::BtNode cond(std::uint32_t id, std::vector<model::ObjectIndex> args = {}) {
  return leaf(Kind::Condition, id, std::move(args));
}
inline model::BtNode notCond(std::uint32_t id, std::vector<model::ObjectIndex> args = {}) {
  return leaf(Kind::Condition, id, std::move(args), true);
}
inline model::BtNode act(std::uint32_t id, std::vector<model::ObjectIndex> args = {}) {
  return leaf(Kind::Action, id, std::move(args));
}

// A domain that only names things: predicates and actions by id, objects of one task set.
struct NamedDomain {
  model::Domain domain;
  model::TaskSet set;
  NamedDomain(const std::vector<std::string>& predicates, const std::vector<std::string>& actions,
              const std::vector<std::string>& objects = {}) {
    for (const std::string& p : predicates) {
      model::Predicate predicate;
      predicate.name = domain.symbols.intern(p);
      domain.predicates.push_back(predicate);
    }
    for (const std::string& a : actions) {
      model::ActionSchema action;
      action.name = domain.symbols.intern(a);
      domain.actions.push_back(action);
    }
    for (const std::string& o : objects) {
      model::Object object;
      object.name = domain.symbols.intern(o);
      set.objects.push_back(object);
    }
  }
  LeafNames names() const { return LeafNames{&domain, &set}; }
};

// Conditions follow a per-tick script (the last entry repeats); each action runs for its scripted
// number of RUNNING ticks and then returns its scripted outcome. Everything is keyed by leaf id.
class ScriptedBackend final : public Backend {
 public:
  struct ActionScript {
    unsigned running_ticks = 1;
    NodeStatus outcome = NodeStatus::Success;
  };
  std::map<std::uint32_t, std::vector<bool>> conditions;  // value at tick 1, 2, ...
  std::map<std::uint32_t, ActionScript> actions;
  std::vector<std::string> log;  // "t2 start A0", "t3 halt A0"
  std::size_t tick = 1;

  bool holds(const model::BtNode& c) override {
    const std::vector<bool>& values = conditions.at(c.id);
    ++evaluations[c.id];
    return values[std::min(tick, values.size()) - 1];
  }
  std::unique_ptr<ActionRun> startAction(const model::BtNode& a) override {
    return std::make_unique<Run>(*this, a.id, actions[a.id]);
  }
  double time() const override { return time_; }
  void advance(double dt) override {
    time_ += dt;
    ++tick;
  }
  std::string fault() const override { return tick >= fault_from_tick ? fault_reason : ""; }
  std::map<std::uint32_t, int> evaluations;
  std::size_t fault_from_tick = std::numeric_limits<std::size_t>::max();  // fault() is fault_reason from this tick on
  std::string fault_reason = "the simulation stalled";

 private:
  class Run final : public ActionRun {
   public:
    Run(ScriptedBackend& b, std::uint32_t id, ActionScript s) : b_(b), id_(id), s_(s) {}
    NodeStatus start() override {
      note("start");
      return step();
    }
    NodeStatus tick() override { return step(); }
    void halt() override { note("halt"); }
    std::string failureReason() const override { return "scripted failure"; }

   private:
    NodeStatus step() {
      if (left_ == 0) return s_.outcome;
      --left_;
      return NodeStatus::Running;
    }
    void note(const char* what) {
      b_.log.push_back("t" + std::to_string(b_.tick) + " " + what + " A" + std::to_string(id_));
    }
    ScriptedBackend& b_;
    std::uint32_t id_;
    ActionScript s_;
    unsigned left_ = s_.running_ticks;
  };
  double time_ = 0;
};

}  // namespace btgc::bt::testing
