// The standard steps behind open, close, reach, lift, retreat, wait and require_empty. Used by
// the registry (primitive.cpp) and by tests; policy code reaches them through the registry by
// name.
#pragma once

#include <memory>

#include "runtime/arm/primitive.h"

namespace btgc::arm {

// Gripper to its widest opening (releases a held object); the arm holds still.
std::unique_ptr<PrimitiveStep> makeOpen(sim::BodyIndex robot);
// Gripper closed until the fingers stop (on an object: the assisted grasp welds it).
std::unique_ptr<PrimitiveStep> makeClose(sim::BodyIndex robot);
// The TCP to `target` (world frame), pointing down, turned by `yaw` about world z (the gripper
// is symmetric, so yaw + 180° is taken when it is closer to the arm's configuration): a straight
// line when feasible, else a joint-space move.
std::unique_ptr<PrimitiveStep> makeReach(sim::BodyIndex robot, const Eigen::Vector3d& target,
                                         double yaw);
// The TCP straight up (world +z) by `distance`, orientation kept.
std::unique_ptr<PrimitiveStep> makeLift(sim::BodyIndex robot, double distance);
// The TCP straight back along its approach axis (−tool z) by `distance`, orientation kept.
std::unique_ptr<PrimitiveStep> makeRetreat(sim::BodyIndex robot, double distance);
// Nothing moves on purpose for `seconds`.
std::unique_ptr<PrimitiveStep> makeWait(double seconds);
// A check, no motion: fails at once when the hand holds an object. For a policy that takes a
// handle or presses with the fingers, so that it can refuse rather than open the hand and drop
// what it carries.
std::unique_ptr<PrimitiveStep> makeRequireEmpty(sim::BodyIndex robot);

}  // namespace btgc::arm
