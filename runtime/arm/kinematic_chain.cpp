#include "runtime/arm/kinematic_chain.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "runtime/arm/urdf_pose.h"

namespace btgc::arm {
namespace {

// The motion of one joint at value `q`, in its own frame.
Eigen::Isometry3d jointMotion(const ChainJoint& joint, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (joint.kind == ChainJoint::Kind::Revolute) {
    m.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  } else {
    m.translation() = q * joint.axis;
  }
  return m;
}

}  // namespace

KinematicChain::KinematicChain(std::vector<ChainJoint> joints, const Eigen::Isometry3d& tip_offset)
    : joints_(std::move(joints)), tip_offset_(tip_offset) {
  if (joints_.empty()) {
    reach_centre_ = tip_offset_.translation();
    return;
  }
  reach_centre_ = joints_[0].origin.translation();
  // |tip - centre| is at most the sum of the lengths of the translations after the first joint,
  // plus the travel of any prismatic joint.
  double reach = tip_offset_.translation().norm();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (i > 0) reach += joints_[i].origin.translation().norm();
    if (joints_[i].kind == ChainJoint::Kind::Prismatic)
      reach += std::max(std::abs(joints_[i].lower), std::abs(joints_[i].upper));
  }
  max_reach_ = reach;
}

std::optional<KinematicChain> KinematicChain::fromUrdf(const urdf::ModelInterface& model,
                                                       const std::string& base_link,
                                                       const std::string& tip_link,
                                                       std::string* error) {
  auto fail = [&](std::string message) -> std::optional<KinematicChain> {
    if (error) *error = std::move(message);
    return std::nullopt;
  };
  if (!model.getLink(base_link)) return fail("the URDF has no link named '" + base_link + "'");
  urdf::LinkConstSharedPtr link = model.getLink(tip_link);
  if (!link) return fail("the URDF has no link named '" + tip_link + "'");

  // Walk from the tip up to the base, then reverse.
  std::vector<urdf::JointConstSharedPtr> path;
  while (link->name != base_link) {
    urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint)
      return fail("link '" + tip_link + "' is not a descendant of link '" + base_link + "'");
    path.push_back(joint);
    link = model.getLink(joint->parent_link_name);
    if (!link) return fail("joint '" + joint->name + "' names an unknown parent link");
  }
  std::reverse(path.begin(), path.end());

  std::vector<ChainJoint> joints;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms not yet used
  for (const urdf::JointConstSharedPtr& joint : path) {
    pending = pending * toIsometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->mimic)
      return fail("joint '" + joint->name + "' mimics another joint; a mimic joint between '" +
                  base_link + "' and '" + tip_link + "' is not supported");
    ChainJoint c;
    c.name = joint->name;
    switch (joint->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: c.kind = ChainJoint::Kind::Revolute; break;
      case urdf::Joint::PRISMATIC: c.kind = ChainJoint::Kind::Prismatic; break;
      default:
        return fail("joint '" + joint->name +
                    "' is floating or planar; only revolute, continuous, prismatic and fixed "
                    "joints can be part of an arm");
    }
    c.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (c.axis.norm() < 1e-12) return fail("joint '" + joint->name + "' has a zero axis");
    c.axis.normalize();
    if (joint->limits) {
      if (joint->type != urdf::Joint::CONTINUOUS) {
        c.lower = joint->limits->lower;
        c.upper = joint->limits->upper;
      }
      c.max_velocity = joint->limits->velocity;
      c.max_effort = joint->limits->effort;
    }
    if (c.lower > c.upper)
      return fail("joint '" + joint->name + "' has a lower limit above its upper limit");
    if (!(c.max_velocity > 0))
      return fail("joint '" + joint->name +
                  "' has no positive velocity limit; trajectories are timed from it");
    c.origin = pending;
    pending.setIdentity();
    joints.push_back(std::move(c));
  }
  return KinematicChain(std::move(joints), pending);
}

std::optional<KinematicChain> KinematicChain::fromUrdfText(const std::string& urdf_xml,
                                                           const std::string& base_link,
                                                           const std::string& tip_link,
                                                           std::string* error) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) {
    if (error) *error = "the URDF text does not parse (urdfdom printed the reason)";
    return std::nullopt;
  }
  return fromUrdf(*model, base_link, tip_link, error);
}

JointVector KinematicChain::lowerLimits() const {
  JointVector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].lower;
  return v;
}

JointVector KinematicChain::upperLimits() const {
  JointVector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].upper;
  return v;
}

bool KinematicChain::withinLimits(const JointVector& q, double tolerance) const {
  for (int i = 0; i < dof(); ++i)
    if (q[i] < joints_[i].lower - tolerance || q[i] > joints_[i].upper + tolerance) return false;
  return true;
}

JointVector KinematicChain::clampToLimits(const JointVector& q) const {
  JointVector c = q;
  for (int i = 0; i < dof(); ++i) c[i] = std::clamp(c[i], joints_[i].lower, joints_[i].upper);
  return c;
}

JointVector KinematicChain::centreConfiguration() const {
  JointVector c = JointVector::Zero(dof());
  for (int i = 0; i < dof(); ++i)
    if (std::isfinite(joints_[i].lower) && std::isfinite(joints_[i].upper))
      c[i] = 0.5 * (joints_[i].lower + joints_[i].upper);
  return c;
}

double KinematicChain::limitProximity(const JointVector& q) const {
  double sum = 0;
  for (int i = 0; i < dof(); ++i) {
    const ChainJoint& j = joints_[i];
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.upper <= j.lower) continue;
    const double x = (q[i] - 0.5 * (j.lower + j.upper)) / (0.5 * (j.upper - j.lower));
    sum += x * x;
  }
  return sum;
}

Eigen::Isometry3d KinematicChain::tipPose(const JointVector& q) const {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) x = x * joints_[i].origin * jointMotion(joints_[i], q[i]);
  return x * tip_offset_;
}

Eigen::Isometry3d KinematicChain::tipPoseAndJacobian(const JointVector& q,
                                                     Jacobian* jacobian) const {
  const int n = dof();
  // World axes and origins of each joint, then the tip; one forward pass.
  Eigen::Matrix3Xd axes(3, n), origins(3, n);
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    x = x * joints_[i].origin;
    axes.col(i) = x.linear() * joints_[i].axis;
    origins.col(i) = x.translation();
    x = x * jointMotion(joints_[i], q[i]);
  }
  x = x * tip_offset_;
  if (jacobian) {
    jacobian->resize(6, n);
    const Eigen::Vector3d tip = x.translation();
    for (int i = 0; i < n; ++i) {
      if (joints_[i].kind == ChainJoint::Kind::Revolute) {
        jacobian->col(i).head<3>() = axes.col(i).cross(tip - origins.col(i));
        jacobian->col(i).tail<3>() = axes.col(i);
      } else {
        jacobian->col(i).head<3>() = axes.col(i);
        jacobian->col(i).tail<3>().setZero();
      }
    }
  }
  return x;
}

std::optional<std::string> findTcpLink(const urdf::ModelInterface& model, std::string* error) {
  std::vector<urdf::LinkSharedPtr> links;
  model.getLinks(links);
  std::vector<std::string> found;
  for (const urdf::LinkSharedPtr& link : links) {
    const std::string& n = link->name;
    if (n == "tcp" || (n.size() > 4 && n.compare(n.size() - 4, 4, "_tcp") == 0)) found.push_back(n);
  }
  if (found.size() == 1) return found[0];
  if (error) {
    *error = found.empty() ? "the URDF has no tool-centre-point link (a link named 'tcp' or "
                             "'<something>_tcp')"
                           : "the URDF has " + std::to_string(found.size()) +
                                 " tool-centre-point links; name the arm's tip link explicitly";
  }
  return std::nullopt;
}

}  // namespace btgc::arm
