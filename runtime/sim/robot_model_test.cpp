#include "runtime/sim/robot_model.h"

#include <doctest/doctest.h>

#include <urdf_model/model.h>

#include "runtime/sim/test_scenes.h"

namespace btgc::sim {
namespace {

struct Loaded {
  SourceMap sources;
  DiagnosticSink diags;
  std::shared_ptr<const RobotModel> robot;

  // "CODE@LINE" of the diagnostic at `i`.
  std::string at(std::size_t i) const {
    const Diagnostic& d = diags.diagnostics().at(i);
    return std::string(info(d.kind).code) + "@" +
           std::to_string(sources.file(d.span.file).lineCol(d.span.begin).line);
  }
};

Loaded load(const std::string& text) {
  Loaded out;
  FileId file = out.sources.add("bad.urdf", text);
  out.robot = parseRobotModel(file, out.sources, out.diags);
  return out;
}

// A two-link arm; `joint` is spliced in as its only joint.
std::string twoLinks(const std::string& joint, const std::string& extra_link = "") {
  return "<robot name=\"r\">\n"                                                   // line 1
         "  <link name=\"base\"/>\n"                                              // 2
         "  <link name=\"arm\">\n"                                                // 3
         "    <inertial><mass value=\"1\"/>"
         "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"  // 4
         "  </link>\n" +                                                          // 5
         extra_link + joint + "</robot>\n";
}

TEST_CASE("the stdlib Panda loads: arm chain to the TCP and two fingers") {
  RealFileSystem fs;
  SourceMap sources;
  DiagnosticSink diags;
  auto robot = loadRobotModel(testing::pandaUrdfPath(), fs, sources, diags);
  for (const Diagnostic& d : diags.diagnostics()) FAIL_CHECK(d.message);
  REQUIRE(robot);
  CHECK(robot->root_link == "panda_link0");
  CHECK(robot->tcp_link == "tcp");
  REQUIRE(robot->arm_joints.size() == 7);
  CHECK(robot->arm_joints[6] == "panda_joint7");
  CHECK(robot->gripper_joints ==
        std::vector<std::string>{"panda_finger_joint1", "panda_finger_joint2"});
  CHECK(robot->urdf->getJoint("panda_joint5")->limits->effort == 12);
}

TEST_CASE("a revolute joint without <limit> is reported at the joint's line") {
  Loaded l = load(twoLinks("  <joint name=\"j\" type=\"revolute\">\n"  // line 6
                           "    <parent link=\"base\"/><child link=\"arm\"/>\n"
                           "  </joint>\n"));
  CHECK_FALSE(l.robot);
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(l.at(0) == "E061@6");
  CHECK(l.diags.diagnostics()[0].message.find("'j'") != std::string::npos);
}

TEST_CASE("a <limit> without velocity is incomplete and reported at the limit's line") {
  Loaded l = load(twoLinks("  <joint name=\"j\" type=\"prismatic\">\n"
                           "    <parent link=\"base\"/><child link=\"arm\"/>\n"
                           "    <limit lower=\"0\" upper=\"1\" effort=\"1\"/>\n"  // line 8
                           "  </joint>\n"));
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(l.at(0) == "E061@8");
}

TEST_CASE("a joint naming an unknown link is reported at the attribute") {
  Loaded l = load(twoLinks("  <joint name=\"j\" type=\"fixed\">\n"
                           "    <parent link=\"base\"/>\n"
                           "    <child link=\"amr\"/>\n"  // line 8
                           "  </joint>\n"));
  CHECK_FALSE(l.robot);
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(l.at(0) == "E062@8");
  CHECK(l.diags.diagnostics()[0].message == "joint 'j' names unknown child link 'amr'");
}

TEST_CASE("zero and negative masses are reported at the mass value") {
  Loaded l = load("<robot name=\"r\">\n"
                  "  <link name=\"a\"/>\n"
                  "  <link name=\"b\"><inertial>\n"
                  "    <mass value=\"0\"/>\n"  // line 4
                  "  </inertial></link>\n"
                  "  <link name=\"c\"><inertial><mass value=\"-2\"/></inertial></link>\n"  // 6
                  "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                  "  <joint name=\"ac\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n"
                  "</robot>\n");
  CHECK_FALSE(l.robot);
  REQUIRE(l.diags.diagnostics().size() == 2);
  CHECK(l.at(0) == "E064@4");
  CHECK(l.at(1) == "E064@6");
  CHECK(l.diags.diagnostics()[1].message.find("mass -2") != std::string::npos);
}

TEST_CASE("a cycle of joints is reported with the links on it") {
  Loaded l = load("<robot name=\"r\">\n"
                  "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
                  "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
                  "  <joint name=\"bc\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
                  "  <joint name=\"ca\" type=\"fixed\"><parent link=\"c\"/><child link=\"a\"/></joint>\n"
                  "</robot>\n");
  CHECK_FALSE(l.robot);
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(info(l.diags.diagnostics()[0].kind).code == std::string("E063"));
  CHECK(l.diags.diagnostics()[0].message.find("'a' -> 'b' -> 'c' -> 'a'") != std::string::npos);
}

TEST_CASE("a link with two parents is not a tree") {
  Loaded l = load("<robot name=\"r\">\n"
                  "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
                  "  <joint name=\"ac\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n"
                  "  <joint name=\"bc\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"  // 4
                  "</robot>\n");
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(l.at(0) == "E063@4");
}

TEST_CASE("floating and planar joints are unsupported") {
  Loaded l = load(twoLinks("  <joint name=\"j\" type=\"floating\">\n"  // line 6
                           "    <parent link=\"base\"/><child link=\"arm\"/>\n"
                           "  </joint>\n"));
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(l.at(0) == "E065@6");
}

TEST_CASE("malformed XML and duplicate names are reported where they are") {
  Loaded bad = load("<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  REQUIRE(bad.diags.diagnostics().size() == 1);
  CHECK(bad.at(0) == "E060@3");
  Loaded dup = load("<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"a\"/>\n</robot>\n");
  REQUIRE(dup.diags.diagnostics().size() == 1);
  CHECK(dup.at(0) == "E067@3");
}

TEST_CASE("what urdfdom alone rejects still becomes a located diagnostic") {
  // A joint without a parent element: structural checks let urdfdom judge it.
  Loaded l = load(twoLinks("  <joint name=\"j\" type=\"fixed\"><child link=\"arm\"/></joint>\n"));
  CHECK_FALSE(l.robot);
  REQUIRE(l.diags.diagnostics().size() == 1);
  CHECK(l.at(0) == "E066@1");
}

TEST_CASE("a missing file is reported at the scene body that names it") {
  RealFileSystem fs;
  SourceMap sources;
  DiagnosticSink diags;
  model::Scene scene;
  model::SceneBody body;
  body.role = model::BodyRole::Robot;
  body.shape.kind = model::Shape::Kind::Urdf;
  body.shape.urdf_path = "/nonexistent/robot.urdf";
  body.span = Span{7, 10, 20};
  scene.bodies.push_back(body);
  RobotModels robots = loadSceneRobots(scene, fs, sources, diags);
  CHECK(robots.empty());
  REQUIRE(diags.diagnostics().size() == 1);
  CHECK(diags.diagnostics()[0].kind == DiagnosticKind::FileNotFound);
  CHECK(diags.diagnostics()[0].span == body.span);
}

}  // namespace
}  // namespace btgc::sim
