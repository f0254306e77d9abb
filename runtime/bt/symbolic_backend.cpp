#include "runtime/bt/symbolic_backend.h"

#include <nlohmann/json.hpp>

namespace btgc::bt {

using Json = nlohmann::ordered_json;  // fields in the documented order

// ---------- AtomTable, SymbolicState

std::size_t AtomTable::Hash::operator()(const GroundAtom& atom) const {
  std::size_t h = std::hash<std::uint32_t>{}(atom.predicate);
  for (model::ObjectIndex arg : atom.args) h = h * 1000003u ^ std::hash<std::uint32_t>{}(arg);
  return h;
}

AtomId AtomTable::intern(const GroundAtom& atom) {
  auto [it, inserted] = index_.emplace(atom, static_cast<AtomId>(atoms_.size()));
  if (inserted) atoms_.push_back(atom);
  return it->second;
}

std::optional<AtomId> AtomTable::find(model::PredicateId predicate,
                                      const std::vector<model::ObjectIndex>& args) const {
  auto it = index_.find(GroundAtom{predicate, args});
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void SymbolicState::set(AtomId atom, bool value) {
  if (atom >= bits_.size()) {
    if (!value) return;
    bits_.resize(atom + 1, false);
  }
  bits_[atom] = value;
}

std::vector<AtomId> SymbolicState::atoms() const {
  std::vector<AtomId> out;
  for (AtomId a = 0; a < bits_.size(); ++a) {
    if (bits_[a]) out.push_back(a);
  }
  return out;
}

// ---------- the action execution

class SymbolicActionRun final : public ActionRun {
 public:
  SymbolicActionRun(SymbolicBackend& backend, std::optional<std::size_t> model,
                    const model::BtNode& leaf)
      : backend_(backend), model_(model), leaf_(leaf) {}

  NodeStatus start() override {
    record(ActionEvent::Kind::Started);
    if (!model_) {
      reason_ = "no ground model for this action";
      return fail();
    }
    const GroundActionModel& action = backend_.model_.actions[*model_];
    for (AtomId atom : action.pre) {
      if (!backend_.state_.has(atom)) {
        reason_ = "precondition " + backend_.atomName(atom) + " does not hold";
        return fail();
      }
    }
    for (AtomId atom : action.pre_absent) {
      if (backend_.state_.has(atom)) {
        reason_ = "precondition not " + backend_.atomName(atom) + " does not hold";
        return fail();
      }
    }
    remaining_ = backend_.options_.running_ticks;
    return remaining_ == 0 ? complete() : NodeStatus::Running;
  }

  NodeStatus tick() override {
    if (remaining_ > 0) --remaining_;
    return remaining_ == 0 ? complete() : NodeStatus::Running;
  }

  void halt() override { record(ActionEvent::Kind::Halted); }
  std::string failureReason() const override { return reason_; }

 private:
  NodeStatus complete() {
    const GroundActionModel& action = backend_.model_.actions[*model_];
    for (AtomId atom : action.del) backend_.state_.set(atom, false);
    for (AtomId atom : action.add) backend_.state_.set(atom, true);
    record(ActionEvent::Kind::Succeeded);
    return NodeStatus::Success;
  }
  NodeStatus fail() {
    record(ActionEvent::Kind::Failed);
    return NodeStatus::Failure;
  }
  void record(ActionEvent::Kind kind) {
    backend_.events_.push_back(ActionEvent{kind, backend_.tick_, model_ ? *model_ : std::size_t(-1),
                                           leaf_.id, leaf_.args});
  }

  SymbolicBackend& backend_;
  std::optional<std::size_t> model_;
  const model::BtNode& leaf_;
  unsigned remaining_ = 0;
  std::string reason_;
};

// ---------- SymbolicBackend

SymbolicBackend::SymbolicBackend(const SymbolicModel& model, SymbolicState initial,
                                 SymbolicOptions options, Disturbance disturbance)
    : model_(model),
      state_(std::move(initial)),
      options_(options),
      disturbance_(std::move(disturbance)),
      rng_(disturbance_.seed) {
  for (std::size_t i = 0; i < model_.actions.size(); ++i) {
    by_action_.emplace(model_.actions[i].action, i);
  }
}

bool SymbolicBackend::holds(const model::BtNode& condition) {
  const std::optional<AtomId> atom = model_.atoms.find(condition.id, condition.args);
  return atom && state_.has(*atom);  // closed world: an atom never interned is false
}

std::optional<std::size_t> SymbolicBackend::findAction(
    model::ActionId action, const std::vector<model::ObjectIndex>& args) const {
  auto [begin, end] = by_action_.equal_range(action);
  std::optional<std::size_t> found;
  for (auto it = begin; it != end; ++it) {
    // The lowest index wins when a model lists the same ground action twice.
    if (model_.actions[it->second].args == args && (!found || it->second < *found)) {
      found = it->second;
    }
  }
  return found;
}

std::unique_ptr<ActionRun> SymbolicBackend::startAction(const model::BtNode& action) {
  return std::make_unique<SymbolicActionRun>(*this, findAction(action.id, action.args), action);
}

void SymbolicBackend::advance(double dt) {
  time_ += dt;
  for (const Disturbance::Flip& flip : disturbance_.script) {
    if (flip.after_tick == tick_) state_.set(flip.atom, flip.value);
  }
  if (disturbance_.flip_probability > 0) {
    std::bernoulli_distribution flip(disturbance_.flip_probability);
    for (AtomId atom : disturbance_.random_atoms) {
      if (random_flips_ >= disturbance_.max_random_flips) break;
      if (flip(rng_)) {
        state_.set(atom, !state_.has(atom));
        ++random_flips_;
      }
    }
  }
  ++tick_;
}

std::string SymbolicBackend::atomName(AtomId atom) const {
  if (atom >= model_.atoms.size()) return "atom " + std::to_string(atom);
  const GroundAtom& ground = model_.atoms.atom(atom);
  model::BtNode leaf;
  leaf.kind = model::BtNode::Kind::Condition;
  leaf.id = ground.predicate;
  leaf.args = ground.args;
  return leafLabel(leaf, model_.names);
}

void SymbolicBackend::addTraceFields(Json& line) const {
  Json atoms = Json::array();
  for (AtomId atom : state_.atoms()) atoms.push_back(atomName(atom));
  line["state"] = std::move(atoms);
}

}  // namespace btgc::bt
