// Robots shared by the arm tests: the Panda's chain from its URDF, and an independent forward
// kinematics of the Panda from the published modified-DH table to check it against.
#pragma once

#include <string>

#include "runtime/arm/kinematic_chain.h"

namespace btgc::arm::testing {

// stdlib/robots/panda.urdf in the source tree.
std::string pandaUrdfPath();
// The chain from panda_link0 to tcp of that file.
KinematicChain pandaChain();
// TCP pose from the modified-DH (Craig) table of robot_facts.md §1.1, plus the flange, the
// −π/4 hand rotation and the 0.1034 m TCP offset. Shares no code with KinematicChain.
Eigen::Isometry3d pandaMdhTcp(const JointVector& q);

}  // namespace btgc::arm::testing
