// A URDF pose (urdfdom) as an Eigen isometry: for the files of runtime/arm that read URDF models.
#pragma once

#include <urdf_model/pose.h>

#include <Eigen/Geometry>

namespace btgc::arm {

inline Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  x.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return x;
}

}  // namespace btgc::arm
