#include "runtime/sense/physical_backend.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "runtime/arm/policy_runner.h"

namespace btgc::sense {

using Json = nlohmann::ordered_json;  // fields in the documented order

namespace {

bt::NodeStatus toNodeStatus(arm::StepStatus status) {
  switch (status) {
    case arm::StepStatus::Running:
      return bt::NodeStatus::Running;
    case arm::StepStatus::Success:
      return bt::NodeStatus::Success;
    case arm::StepStatus::Failure:
      return bt::NodeStatus::Failure;
  }
  return bt::NodeStatus::Failure;
}

}  // namespace

// One execution of an action's policy. It registers with the backend while its policy runs so
// that PhysicalBackend::advance() ticks it at the control rate.
class PolicyActionRun final : public bt::ActionRun {
 public:
  PolicyActionRun(PhysicalBackend& backend, const model::BtNode& leaf)
      : backend_(backend), leaf_(leaf) {}
  ~PolicyActionRun() override { unregister(); }

  bt::NodeStatus start() override {
    const PredicateSensor& sensor = backend_.sensor_;
    const model::Domain& domain = sensor.domain();
    record_.action = bt::leafLabel(leaf_, {&domain, &sensor.taskSet()});
    record_.start = backend_.world_.time();
    if (leaf_.id >= domain.actions.size())
      return fail("unknown action id " + std::to_string(leaf_.id));
    const model::ActionSchema& action = domain.actions[leaf_.id];
    PolicyChoice choice;
    if (auto it = backend_.options_.policies.find(leaf_.id);
        it != backend_.options_.policies.end()) {
      choice = it->second;
    } else if (!action.policies.empty()) {
      choice.policy = action.policies.front();
    }
    if (choice.policy >= domain.policies.size()) return fail("the action has no policy template");
    const model::PolicyTemplate& policy = domain.policies[choice.policy];
    record_.policy = domain.nameOf(policy.name);

    // Policy parameters take the action's arguments of the same name (the checker ensures they
    // exist, E039).
    arm::PolicyBinding binding;
    binding.hyperparameters = choice.hyperparameters;
    for (const model::Parameter& param : policy.params) {
      auto same = std::find_if(action.params.begin(), action.params.end(),
                               [&](const model::Parameter& p) { return p.name == param.name; });
      const std::size_t i = static_cast<std::size_t>(same - action.params.begin());
      if (same == action.params.end() || i >= leaf_.args.size()) {
        return fail("policy parameter '" + domain.nameOf(param.name) + "' has no argument");
      }
      const model::ObjectIndex object = leaf_.args[i];
      const model::TaskSet& set = sensor.taskSet();
      if (object >= set.objects.size() || set.objects[object].scene_body == model::kNone) {
        return fail("argument " + std::to_string(i + 1) + " is not a body of the scene");
      }
      binding.objects.push_back(set.objects[object].scene_body);
    }
    const model::Scene& scene = domain.scenes.at(sensor.taskSet().scene);
    runner_ = std::make_unique<arm::PolicyRunner>(domain, scene, policy, std::move(binding),
                                                  arm::standardPrimitives(), backend_.options_.arm);
    const bt::NodeStatus status = toNodeStatus(runner_->start(backend_.world_));
    if (status == bt::NodeStatus::Running) {
      backend_.running_.push_back(this);
      return status;
    }
    return finish(status);
  }

  bt::NodeStatus tick() override {
    bt::NodeStatus status = toNodeStatus(runner_->status());
    if (status == bt::NodeStatus::Running &&
        backend_.world_.time() - record_.start > backend_.options_.action_timeout) {
      runner_->halt(backend_.world_);
      reason_ =
          "did not finish within " + std::to_string(int(backend_.options_.action_timeout)) + " s";
      status = bt::NodeStatus::Failure;
    }
    return status == bt::NodeStatus::Running ? status : finish(status);
  }

  void halt() override {
    if (runner_ && runner_->status() == arm::StepStatus::Running) runner_->halt(backend_.world_);
    unregister();
    record_.end = backend_.world_.time();
    record_.status = bt::NodeStatus::Idle;
    record_.reason = "halted";
    backend_.executions_.push_back(record_);
  }

  std::string failureReason() const override { return reason_; }

  // Advances this execution's policy after the world advanced dt.
  void controlTick(double dt) {
    if (runner_->status() != arm::StepStatus::Running) return;
    runner_->tick(backend_.world_, dt);
    if (runner_->report().stalled && backend_.fault_.empty())
      backend_.fault_ = runner_->report().reason;
  }

 private:
  bt::NodeStatus fail(std::string reason) {
    reason_ = std::move(reason);
    return finish(bt::NodeStatus::Failure);
  }

  bt::NodeStatus finish(bt::NodeStatus status) {
    unregister();
    if (status == bt::NodeStatus::Failure && reason_.empty() && runner_) {
      reason_ = runner_->report().reason;
    }
    record_.end = backend_.world_.time();
    record_.status = status;
    record_.reason = reason_;
    backend_.executions_.push_back(record_);
    return status;
  }

  void unregister() {
    auto& running = backend_.running_;
    running.erase(std::remove(running.begin(), running.end(), this), running.end());
  }

  PhysicalBackend& backend_;
  const model::BtNode& leaf_;
  std::unique_ptr<arm::PolicyRunner> runner_;
  ExecutionRecord record_;
  std::string reason_;
};

PhysicalBackend::PhysicalBackend(sim::World& world, const PredicateSensor& sensor,
                                 PhysicalOptions options)
    : world_(world), sensor_(sensor), options_(std::move(options)) {}

PhysicalBackend::~PhysicalBackend() = default;

bool PhysicalBackend::holds(const model::BtNode& condition) {
  std::optional<bool> value = sensor_.holds(world_, condition.id, condition.args);
  if (!value) {
    model::BtNode atom = condition;
    atom.negated = false;
    const std::string label = bt::leafLabel(atom, {&sensor_.domain(), &sensor_.taskSet()});
    if (std::find(unsensed_.begin(), unsensed_.end(), label) == unsensed_.end()) {
      unsensed_.push_back(label);
    }
    return false;
  }
  return *value;
}

std::unique_ptr<bt::ActionRun> PhysicalBackend::startAction(const model::BtNode& action) {
  return std::make_unique<PolicyActionRun>(*this, action);
}

double PhysicalBackend::time() const { return world_.time(); }

void PhysicalBackend::advance(double dt) {
  const double period = options_.arm.control_period;
  const int steps = std::max(1, static_cast<int>(std::lround(dt / period)));
  const double h = dt / steps;
  for (int i = 0; i < steps && fault_.empty(); ++i) {
    world_.advance(h);
    // A copy: a policy that finishes does not unregister until the BT ticks it.
    for (PolicyActionRun* run : std::vector<PolicyActionRun*>(running_)) run->controlTick(h);
  }
  if (disturbance_) disturbance_(world_, world_.time());
}

void PhysicalBackend::addTraceFields(Json& line) const {
  Json robots = Json::object();
  for (sim::BodyIndex r : world_.bodies(model::BodyRole::Robot)) {
    const Eigen::VectorXd q = world_.q(r);
    robots[world_.name(r)] = {{"q", std::vector<double>(q.data(), q.data() + q.size())},
                              {"gripper", world_.gripperWidth(r)}};
  }
  Json objects = Json::object();
  for (sim::BodyIndex o : world_.bodies(model::BodyRole::Object)) {
    const Eigen::Isometry3d pose = world_.pose(o);
    const Eigen::Quaterniond rotation(pose.linear());
    const Eigen::Vector3d p = pose.translation();
    objects[world_.name(o)] = {p.x(),        p.y(),        p.z(),       rotation.w(),
                               rotation.x(), rotation.y(), rotation.z()};
  }
  line["robots"] = std::move(robots);
  line["objects"] = std::move(objects);
}

}  // namespace btgc::sense
