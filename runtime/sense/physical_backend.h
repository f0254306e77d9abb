// The physical BT backend: Condition leaves are sensed from the simulated world on every tick;
// Action leaves run a policy template through the arm layer's PolicyRunner, RUNNING while it
// runs, halted (the arm holds still) when a reactive parent preempts them. Between ticks the
// backend advances the world in control periods, ticking every running policy.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/arm/arm_run_context.h"
#include "runtime/bt/bt.h"
#include "runtime/sense/sense.h"

namespace btgc::arm {
class PolicyRunner;
}

namespace btgc::sense {

// Which policy template an action runs, with which hyperparameters (SI; empty: the defaults).
struct PolicyChoice {
  model::PolicyId policy = model::kNone;
  std::vector<double> hyperparameters;
};

struct PhysicalOptions {
  // Per action; an action not listed runs its first candidate policy with default values.
  std::map<model::ActionId, PolicyChoice> policies;
  arm::ArmOptions arm;
  double action_timeout = 60;  // s of world time one execution may take before it fails
};

// One action execution as the run saw it (for timelines and reports).
struct ExecutionRecord {
  std::string action;                               // "Pick(panda, a, table)"
  std::string policy;                               // "top_grasp"
  double start = 0, end = 0;                        // world time
  bt::NodeStatus status = bt::NodeStatus::Running;  // SUCCESS, FAILURE, or IDLE when halted
  std::string reason;                               // why it failed / "halted"
};

class PolicyActionRun;

class PhysicalBackend final : public bt::Backend {
 public:
  // `world`, `sensor` (and its domain and task set) must outlive the backend.
  PhysicalBackend(sim::World& world, const PredicateSensor& sensor, PhysicalOptions options = {});
  ~PhysicalBackend() override;

  bool holds(const model::BtNode& condition) override;
  std::unique_ptr<bt::ActionRun> startAction(const model::BtNode& action) override;
  double time() const override;
  // Stops advancing once a policy run stalled the simulation (fault()).
  void advance(double dt) override;
  std::string fault() const override { return fault_; }
  // "robots": {name: {"q": [...], "gripper": width}}, "objects": {name: [x, y, z, qw, qx, qy, qz]}
  void addTraceFields(nlohmann::ordered_json& line) const override;

  // Called after every advance(), with the world time: how tests move objects mid-run.
  void setDisturbance(std::function<void(sim::World&, double time)> disturbance) {
    disturbance_ = std::move(disturbance);
  }

  sim::World& world() { return world_; }
  const PredicateSensor& sensor() const { return sensor_; }
  const std::vector<ExecutionRecord>& executions() const { return executions_; }
  // Condition leaves that could not be sensed (each read as false), by label, once each.
  const std::vector<std::string>& unsensed() const { return unsensed_; }

 private:
  friend class PolicyActionRun;
  sim::World& world_;
  const PredicateSensor& sensor_;
  PhysicalOptions options_;
  std::vector<PolicyActionRun*> running_;  // executions the world advance must tick
  std::vector<ExecutionRecord> executions_;
  std::vector<std::string> unsensed_;
  std::function<void(sim::World&, double)> disturbance_;
  std::string fault_;  // the reason of the policy run that stalled the simulation
};

}  // namespace btgc::sense
