#include "runtime/arm/arm_run_context.h"

namespace btgc::arm {

const Arm* ArmRunContext::arm(const sim::World& world, sim::BodyIndex robot, std::string* error) {
  auto found = arms_.find(robot);
  if (found != arms_.end()) {
    if (world.hasMobileBase(robot)) refreshMobileArm(world, *found->second);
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
  auto arm = std::make_unique<Arm>(Arm{robot, *chain, world.basePose(robot)});
  if (world.hasMobileBase(robot)) {
    mobile_chains_.emplace(robot, std::move(*chain));
    refreshMobileArm(world, *arm);
  }
  return arms_.emplace(robot, std::move(arm)).first->second.get();
}

void ArmRunContext::refreshMobileArm(const sim::World& world, Arm& arm) const {
  // Every motion plans from where the base is now.
  arm.base = world.basePose(arm.robot);
  // The torso (a prismatic joint on a mobile robot's chain) stays where it is: the IK would
  // otherwise take most of every vertical hand motion on it, at its 0.1 m/s (a 10 cm descent of
  // a Fetch's hand took 3.5 s). Navigation sets it for the place it drives to.
  const KinematicChain& full = mobile_chains_.at(arm.robot);
  const sim::JointSetpoint& setpoint = world.setpoint(arm.robot);
  const Eigen::VectorXd q =
      setpoint.q.size() == full.dof() ? setpoint.q : Eigen::VectorXd(world.q(arm.robot));
  std::vector<ChainJoint> joints = full.joints();
  for (int i = 0; i < full.dof(); ++i)
    if (joints[i].kind == ChainJoint::Kind::Prismatic) joints[i].lower = joints[i].upper = q[i];
  arm.chain = KinematicChain(std::move(joints), full.tipOffset());
}

}  // namespace btgc::arm
