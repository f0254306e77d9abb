#include "runtime/sim/test_scenes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace btgc::sim::testing {

std::string pandaUrdfPath() { return std::string(BTGC_SOURCE_ROOT) + "/stdlib/robots/panda.urdf"; }

BodyIndex SceneBuilder::robot(const std::string& name, const model::Vec3& at, double yaw) {
  model::SceneBody body;
  body.name = domain.symbols.intern(name);
  body.role = model::BodyRole::Robot;
  body.shape.kind = model::Shape::Kind::Urdf;
  body.shape.urdf_path = pandaUrdfPath();
  body.pose.position = at;
  body.pose.yaw = yaw;
  scene.bodies.push_back(body);
  return static_cast<BodyIndex>(scene.bodies.size() - 1);
}

std::string fetchUrdfPath() { return std::string(BTGC_SOURCE_ROOT) + "/stdlib/robots/fetch.urdf"; }

BodyIndex SceneBuilder::fetch(const std::string& name, const model::Vec3& at, double yaw) {
  BodyIndex body = robot(name, at, yaw);
  scene.bodies[body].shape.urdf_path = fetchUrdfPath();
  return body;
}

Eigen::Isometry3d fetchTableTcp(const Eigen::VectorXd& q) {
  auto move = [](double x, double y, double z) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
  };
  auto turn = [](double angle, const Eigen::Vector3d& axis) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis));
  };
  const Eigen::Vector3d X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
                        Z = Eigen::Vector3d::UnitZ();
  return move(-0.086875, 0, 0.37743) * move(0, 0, q[0]) *  // torso_lift_joint
         move(0.119525, 0, 0.34858) * turn(q[1], Z) *      // shoulder_pan_joint
         move(0.117, 0, 0.06) * turn(q[2], Y) *            // shoulder_lift_joint
         move(0.219, 0, 0) * turn(q[3], X) *               // upperarm_roll_joint
         move(0.133, 0, 0) * turn(q[4], Y) *               // elbow_flex_joint
         move(0.197, 0, 0) * turn(q[5], X) *               // forearm_roll_joint
         move(0.1245, 0, 0) * turn(q[6], Y) *              // wrist_flex_joint
         move(0.1385, 0, 0) * turn(q[7], X) *              // wrist_roll_joint
         move(0.16645, 0, 0) *                             // gripper_axis
         turn(M_PI / 2, Y);                                // tcp: z along the approach
}

BodyIndex SceneBuilder::urdfFixture(const std::string& name, const std::string& file,
                                    const model::Vec3& at, double yaw) {
  model::SceneBody body;
  body.name = domain.symbols.intern(name);
  body.role = model::BodyRole::Fixture;
  body.shape.kind = model::Shape::Kind::Urdf;
  body.shape.urdf_path = std::string(BTGC_SOURCE_ROOT) + "/stdlib/robots/fixtures/" + file;
  body.pose.position = at;
  body.pose.yaw = yaw;
  scene.bodies.push_back(body);
  return static_cast<BodyIndex>(scene.bodies.size() - 1);
}

BodyIndex SceneBuilder::box(const std::string& name, model::BodyRole role, const model::Vec3& size,
                            const model::Vec3& at, double mass, double yaw) {
  model::SceneBody body;
  body.name = domain.symbols.intern(name);
  body.role = role;
  body.shape.kind = model::Shape::Kind::Box;
  body.shape.size = size;
  body.pose.position = at;
  body.pose.yaw = yaw;
  body.mass = mass;
  scene.bodies.push_back(body);
  return static_cast<BodyIndex>(scene.bodies.size() - 1);
}

std::unique_ptr<World> buildWorld(const SceneBuilder& builder, const WorldOptions& options) {
  RealFileSystem fs;
  SourceMap sources;
  DiagnosticSink diags;
  RobotModels robots = loadSceneRobots(builder.scene, fs, sources, diags);
  std::unique_ptr<World> world = World::build(builder.domain, builder.scene, robots, diags, options);
  if (!world || !diags.diagnostics().empty()) {
    std::string messages;
    for (const Diagnostic& d : diags.diagnostics()) messages += d.message + "\n";
    throw std::runtime_error("the test scene does not build:\n" + messages);
  }
  return world;
}

Eigen::VectorXd readyPose() {
  Eigen::VectorXd q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

// ^{i-1}T_i = RotX(alpha_{i-1}) · TransX(a_{i-1}) · RotZ(q_i) · TransZ(d_i), then the flange
// (d = 0.107), the hand (-pi/4 about z) and the TCP (0.1034 along z).
Eigen::Isometry3d mdhTcp(const Eigen::VectorXd& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    T = T * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()) *
        Eigen::Translation3d(a[i], 0, 0) * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(0, 0, d[i]);
  }
  return T * Eigen::Translation3d(0, 0, 0.107) *
         Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, 0.1034);
}

Eigen::VectorXd handDownAt(double x, double z) {
  Eigen::VectorXd q = readyPose();
  auto tcp = [&](double q2, double q4) {
    Eigen::VectorXd p = q;
    p[1] = q2;
    p[3] = q4;
    p[5] = q2 - q4;  // keeps the hand pointing straight down
    Eigen::Vector3d t = mdhTcp(p).translation();
    return Eigen::Vector2d(t.x(), t.z());
  };
  Eigen::Vector2d v(q[1], q[3]), target(x, z);
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Vector2d error = target - tcp(v[0], v[1]);
    if (error.norm() < 1e-10) break;
    Eigen::Matrix2d J;
    const double h = 1e-7;
    J.col(0) = (tcp(v[0] + h, v[1]) - tcp(v[0], v[1])) / h;
    J.col(1) = (tcp(v[0], v[1] + h) - tcp(v[0], v[1])) / h;
    v += J.colPivHouseholderQr().solve(error);
  }
  q[1] = std::remainder(v[0], 2 * M_PI);  // Newton may land a turn away
  q[3] = std::remainder(v[1], 2 * M_PI);
  q[5] = q[1] - q[3];
  return q;
}

Eigen::VectorXd handDownAbove(double x, double y, double z) {
  Eigen::VectorXd q = handDownAt(std::hypot(x, y), z);
  double turn = std::atan2(y, x);
  q[0] = turn;
  // Joint 7 points down, so which sign undoes joint 1's turn is read off the forward kinematics.
  Eigen::VectorXd other = q;
  q[6] = M_PI / 4 + turn;
  other[6] = M_PI / 4 - turn;
  return mdhTcp(q).linear()(0, 0) >= mdhTcp(other).linear()(0, 0) ? q : other;
}

JointSetpoint minimumJerk(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double t,
                          double T) {
  double s = std::clamp(t / T, 0.0, 1.0);
  double blend = s * s * s * (10 - 15 * s + 6 * s * s);
  double rate = 30 * s * s * (1 - s) * (1 - s) / T;
  double accel = 60 * s * (1 - s) * (1 - 2 * s) / (T * T);
  return JointSetpoint{from + blend * (to - from), rate * (to - from), accel * (to - from)};
}

}  // namespace btgc::sim::testing
