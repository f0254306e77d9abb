// A serial kinematic chain from a base link to a tip link (the tool centre point), read from a
// URDF model: the fixed transforms between joints, each joint's axis and limits. Pure Eigen, so
// forward kinematics and Jacobians cost microseconds and do not touch the simulation.
//
// Frames: every pose is expressed in the base link's frame. The Jacobian maps joint velocities
// to the tip's spatial velocity [linear; angular], both in the base frame, the angular part
// about the tip origin's velocity point (the geometric Jacobian).
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace btgc::arm {

using JointVector = Eigen::VectorXd;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct ChainJoint {
  enum class Kind { Revolute, Prismatic };
  std::string name;
  Kind kind = Kind::Revolute;
  // From the previous moving joint's frame (or the base) to this joint's frame, at q = 0.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // unit, in this joint's frame
  double lower = -std::numeric_limits<double>::infinity();  // rad or m; continuous: infinite
  double upper = std::numeric_limits<double>::infinity();
  double max_velocity = 0;  // rad/s or m/s
  double max_effort = 0;    // N·m or N
};

class KinematicChain {
 public:
  // The chain from `base_link` to `tip_link`, which must be its descendant. Fixed joints are
  // folded into the neighbouring transforms; floating and planar joints are rejected. On
  // failure returns nullopt and sets *error to a sentence naming the link or joint at fault.
  static std::optional<KinematicChain> fromUrdf(const urdf::ModelInterface& model,
                                                const std::string& base_link,
                                                const std::string& tip_link, std::string* error);
  // Parses URDF text first (urdfdom); a parse failure is reported through *error.
  static std::optional<KinematicChain> fromUrdfText(const std::string& urdf_xml,
                                                    const std::string& base_link,
                                                    const std::string& tip_link,
                                                    std::string* error);
  // Builds a chain directly (tests, robots not described by URDF).
  KinematicChain(std::vector<ChainJoint> joints, const Eigen::Isometry3d& tip_offset);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  const Eigen::Isometry3d& tipOffset() const { return tip_offset_; }
  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  bool withinLimits(const JointVector& q, double tolerance = 1e-9) const;
  JointVector clampToLimits(const JointVector& q) const;
  // The middle of every joint's range (0 for continuous joints): a posture far from all limits.
  JointVector centreConfiguration() const;
  // How close q is to the limits: Σ ((q_i − centre_i) / half-range_i)², 0 at the centre, 1 for
  // each joint on a limit. Continuous joints count nothing.
  double limitProximity(const JointVector& q) const;

  // Forward kinematics: the tip's pose in the base frame.
  Eigen::Isometry3d tipPose(const JointVector& q) const;
  // The tip pose and the 6 x dof geometric Jacobian in one pass.
  Eigen::Isometry3d tipPoseAndJacobian(const JointVector& q, Jacobian* jacobian) const;

  // An upper bound on how far the tip can get from `reachCentre()`: the first joint's origin
  // (the shoulder for an arm whose first axis is vertical). Used to reject far targets at once.
  const Eigen::Vector3d& reachCentre() const { return reach_centre_; }
  double maxReach() const { return max_reach_; }

 private:
  std::vector<ChainJoint> joints_;
  Eigen::Isometry3d tip_offset_;  // from the last joint's frame to the tip
  Eigen::Vector3d reach_centre_ = Eigen::Vector3d::Zero();
  double max_reach_ = 0;
};

// Returns the URDF's tool-centre-point link: a link named "tcp" or whose name ends in "_tcp".
// nullopt (and *error) when there is none or more than one.
std::optional<std::string> findTcpLink(const urdf::ModelInterface& model, std::string* error);

}  // namespace btgc::arm
