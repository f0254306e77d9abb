#include "runtime/arm/test_robots.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <stdexcept>

namespace btgc::arm::testing {

std::string pandaUrdfPath() { return std::string(BTGC_SOURCE_ROOT) + "/stdlib/robots/panda.urdf"; }

KinematicChain pandaChain() {
  std::string error;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(pandaUrdfPath());
  if (!model) throw std::runtime_error("cannot parse " + pandaUrdfPath());
  auto chain = KinematicChain::fromUrdf(*model, "panda_link0", "tcp", &error);
  if (!chain) throw std::runtime_error(error);
  return *chain;
}

Eigen::Isometry3d pandaMdhTcp(const JointVector& q) {
  // Rows: a_{i-1}, d_i, alpha_{i-1}; ^{i-1}T_i = RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
  const double table[8][3] = {{0, 0.333, 0},
                              {0, 0, -M_PI / 2},
                              {0, 0.316, M_PI / 2},
                              {0.0825, 0, M_PI / 2},
                              {-0.0825, 0.384, -M_PI / 2},
                              {0, 0, M_PI / 2},
                              {0.088, 0, M_PI / 2},
                              {0, 0.107, 0}};
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 8; ++i) {
    const double a = table[i][0], d = table[i][1], alpha = table[i][2];
    const double theta = i < 7 ? q[i] : 0.0;
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    const double ct = std::cos(theta), st = std::sin(theta);
    Eigen::Matrix4d link;
    link << ct, -st, 0, a,               //
        st * ca, ct * ca, -sa, -d * sa,  //
        st * sa, ct * sa, ca, d * ca,    //
        0, 0, 0, 1;
    t = t * link;
  }
  // Hand: −π/4 about the flange z; TCP: 0.1034 m along the hand z.
  Eigen::Matrix4d hand = Eigen::Matrix4d::Identity();
  const double c = std::cos(-M_PI / 4), s = std::sin(-M_PI / 4);
  hand(0, 0) = c, hand(0, 1) = -s, hand(1, 0) = s, hand(1, 1) = c;
  hand(2, 3) = 0.1034;
  Eigen::Isometry3d x;
  x.matrix() = t * hand;
  return x;
}

}  // namespace btgc::arm::testing
