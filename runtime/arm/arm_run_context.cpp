#include "runtime/arm/arm_run_context.h"

namespace btgc::arm {

const Arm* ArmRunContext::arm(const sim::World& world, sim::BodyIndex robot, std::string* error) {
  auto found = arms_.find(robot);
  if (found != arms_.end()) {
    // A mobile base moves the chain's base: every motion plans from where the base is now.
    found->second->base = world.basePose(robot);
    return found->second.get();
  }
  if (robot >= world.bodyCount() || world.role(robot) != model::BodyRole::Robot) {
    *error = "'" + (robot < world.bodyCount() ? world.name(robot) : std::string("?")) +
             "' is not a robot";
    return nullptr;
  }
  const sim::RobotModel& model = world.robotModel(robot);
  if (model.tcp_link.empty() || !model.urdf) {
    *error = "robot '" + world.name(robot) + "' has no tool-centre-point link to move";
    return nullptr;
  }
  std::optional<KinematicChain> chain =
      KinematicChain::fromUrdf(*model.urdf, model.root_link, model.tcp_link, error);
  if (!chain) return nullptr;
  const std::vector<std::string>& names = world.jointNames(robot);
  bool same = static_cast<int>(names.size()) == chain->dof();
  for (int i = 0; same && i < chain->dof(); ++i) same = names[i] == chain->joints()[i].name;
  if (!same) {
    *error = "robot '" + world.name(robot) +
             "': the world's arm joints differ from the URDF chain to its TCP";
    return nullptr;
  }
  auto arm = std::make_unique<Arm>(Arm{robot, std::move(*chain), world.basePose(robot)});
  return arms_.emplace(robot, std::move(arm)).first->second.get();
}

}  // namespace btgc::arm
