#include "runtime/sim/test_scenes.h"

#include <doctest/doctest.h>

#include <cmath>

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
  for (const Diagnostic& d : diags.diagnostics()) FAIL_CHECK(d.message);
  REQUIRE(world);
  return world;
}

Eigen::VectorXd readyPose() {
  Eigen::VectorXd q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

}  // namespace btgc::sim::testing
