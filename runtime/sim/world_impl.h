// Private to runtime/sim: the Simbody side of a World. Included only by runtime/sim .cpp files.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Simbody.h>

#include "runtime/sim/world.h"

namespace urdf {
class Joint;
class Link;
}

namespace btgc::sim {

// A solid that takes part in contact: an object's box (or the box/sphere standing in for its
// shape), a fixture's box, or the floor. Probe points (box corners, inset) are tested against
// the target volumes of the other solids.
struct ContactSolid {
  enum class Volume { Box, Sphere, HalfSpace } volume = Volume::Box;
  BodyIndex body = kFloor;                   // scene body, or kFloor
  SimTK::MobilizedBodyIndex mobod;           // Ground for fixtures and the floor
  SimTK::Transform X_BS;                     // the solid's frame in the mobilized body's frame
  SimTK::Vec3 half_extents{0};               // Box; Sphere: radius in [0]; HalfSpace: height in [2]
  std::vector<SimTK::Vec3> probes;           // in the solid's frame
  double bounding_radius = 0;                // about the solid's origin; HalfSpace: infinite
  // Stiffness share of each probe point: a face lattice of n points is as stiff as 4 corners.
  double point_weight = 1;
  bool is_static = true;
};

// One probe point inside another solid's target volume.
struct ContactPoint {
  std::uint32_t probe_solid = 0, target_solid = 0, probe = 0;  // indices
  SimTK::Vec3 point;     // the probe point, ground frame
  SimTK::UnitVec3 normal;  // out of the target, ground frame
  double depth = 0;      // penetration along -normal (negative: a gap)
};

// What changes between steps besides the Simbody State: commands and the grasp state.
struct RobotControl {
  JointSetpoint setpoint;        // read by the controller force
  Eigen::VectorXd kp, kd;        // gains; kd from the mass matrix at the last setpoint
  double gripper_command = 0;    // commanded opening width
  double width_at_last_check = 0;  // measured opening at the previous grasp check
  std::optional<BodyIndex> held;
  std::size_t held_weld = 0;     // into World::Impl::welds, when held
  double held_width = 0;         // the held object's width between the fingers
  std::optional<std::size_t> held_handle;  // into World::Impl::handle_grips, when gripping one
  // Set when `held` is held by an elastic grip (a second hand on a held object, or a hand away
  // from the object's grasp point): the object's frame in the TCP frame, kept by GripForce.
  std::optional<SimTK::Transform> elastic_grip;
  // Let go of `held` in the instant another hand grips it (a handover: no moment with two).
  bool release_when_taken = false;
  BaseSetpoint base;  // a mobile base's setpoint (runtime/sim/mobile_base.cpp)
};

struct RobotInstance {
  BodyIndex body = 0;
  std::shared_ptr<const RobotModel> model;
  std::map<std::string, SimTK::MobilizedBodyIndex> link_mobods;
  std::vector<SimTK::MobilizedBodyIndex> arm_mobods;     // one per arm joint (1 dof each)
  std::vector<SimTK::MobilizedBodyIndex> finger_mobods;  // one per gripper joint
  std::vector<int> arm_u, finger_u;  // their mobility (u) indices, fixed once the model is built
  std::vector<std::string> joint_names;
  std::vector<JointLimit> limits;
  std::vector<JointLimit> finger_limits;
  SimTK::MobilizedBodyIndex tcp_mobod;                   // invalid when the robot has no TCP
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // where the scene put it
  // A mobile base (RobotModel::base_joint): the base link's Planar mobilizer, its first
  // mobility index (u = yaw rate, then x and y velocity, ground frame) and the mass and yaw
  // inertia the base controller's gains are set for.
  SimTK::MobilizedBodyIndex base_mobod;  // invalid for a welded robot
  int base_u = -1;
  double base_mass = 0, base_yaw_inertia = 0;

  RobotControl control;  // commands and grasp state: what a snapshot saves besides the State
  mutable Eigen::VectorXd last_torques;  // written by the controller, for tests and traces
};

struct GraspWeld {
  std::size_t robot = 0;        // into Impl::robots
  BodyIndex object = 0;
  double yaw = 0;               // hand-relative yaw of this variant
  SimTK::ConstraintIndex constraint;
};

// The hand gripping a fixture's handle: a Ball constraint between the TCP and the handle link's
// origin. Articulated parts are moved through it by the arm; the hand keeps its own orientation.
struct HandleGrip {
  std::size_t robot = 0;       // into Impl::robots
  BodyIndex fixture = 0;
  SimTK::MobilizedBodyIndex handle_mobod;  // the handle link
  SimTK::ConstraintIndex constraint;
};

// An articulated fixture built from a URDF (runtime/sim/fixtures.cpp): its links, the joint that
// opens it, and its interior.
struct FixtureInstance {
  std::map<std::string, SimTK::MobilizedBodyIndex> link_mobods;
  SimTK::MobilizedBodyIndex articulation;  // invalid when nothing moves
  JointLimit articulation_limit;
  bool articulation_revolute = true;
  std::string articulation_joint;
  std::optional<std::pair<std::string, SimTK::Vec3>> interior;  // link, half extents
};

// Switches: any fixture with a `button` (a URDF link or a scene keypoint). State that the
// World's rules change between steps, saved in snapshots.
// A TCP within this distance of a button, moving slower than this, presses it; it toggles on
// entering the zone. A press comes to rest on the button; a hand sweeping past does not press.
inline constexpr double kPressRadius = 0.015;  // m
inline constexpr double kPressSpeed = 0.05;    // m/s
// Spots for objects on a fixture keep this much more room round the press zone (the fingers
// are wider than the TCP point).
inline constexpr double kButtonClearance = 0.02;  // m
struct FixtureState {
  bool switched_on = false;
  bool pressed = false;  // a TCP is in the button's press zone (a press toggles on entering it)
};

// A vessel: an object with a `mouth` keypoint holds liquid (runtime/sim/liquids.cpp).
struct VesselState {
  SimTK::Vec3 mouth{0};   // the mouth keypoint, object frame
  double capacity = 0;    // m³: the shape's volume
  double volume = 0;      // m³ of liquid in it
};

struct ObjectInstance {
  SimTK::MobilizedBodyIndex mobod;
  SimTK::Vec3 grasp_point{0};
};

struct World::Impl {
  WorldOptions options;
  std::vector<model::SceneBody> bodies;   // copies of the scene's bodies
  std::vector<std::string> names;
  double floor_height = 0;
  Symbol keypoint_grasp;                  // the `grasp` keypoint's name, if interned

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::unique_ptr<SimTK::Force::Gravity> gravity;

  std::vector<RobotInstance> robots;
  std::vector<std::optional<std::size_t>> robot_of_body;  // scene body -> robots index
  std::map<BodyIndex, ObjectInstance> objects;
  std::vector<GraspWeld> welds;
  std::map<BodyIndex, FixtureInstance> fixtures;  // URDF fixtures
  std::vector<HandleGrip> handle_grips;
  std::map<BodyIndex, FixtureState> switches;     // fixtures with a button
  Symbol keypoint_button;
  std::map<BodyIndex, VesselState> vessels;       // objects with a mouth
  Symbol keypoint_mouth;
  double spilled = 0;                             // m³ poured onto nothing
  std::map<BodyIndex, double> heat;               // s an object has spent in a running appliance
  std::vector<ContactSolid> solids;

  std::unique_ptr<SimTK::SemiExplicitEuler2Integrator> integrator;
  const class ContactForce* contact = nullptr;  // owned by the force subsystem
  WorldStatistics statistics;                    // totals of integrators replaced by restarts

  const SimTK::State& state() const { return integrator->getState(); }
  // Replaces the integrator's state (after a teleport or a weld change) and restarts it.
  void reinitialize(SimTK::State& state);

  RobotInstance& robot(BodyIndex body);
  const RobotInstance& robot(BodyIndex body) const;
  const ObjectInstance& object(BodyIndex body) const;
  ObjectInstance& object(BodyIndex body);

  std::size_t robotIndex(BodyIndex body) const;

  // grasp.cpp
  void updateGrasps();  // engages and releases assisted grasps between steps
  // Moves the object onto the weld frame nearest to its pose (or to `yaw`) and enables the weld,
  // in `state`. False when no weld variant is within the snapping tolerance.
  bool weldInState(SimTK::State& state, std::size_t robot, BodyIndex object,
                   std::optional<double> yaw);
  void unweldInState(SimTK::State& state, std::size_t robot);
  double widthBetweenFingers(const SimTK::State& state, std::size_t robot, BodyIndex object) const;
  // Places a held object exactly on its weld frame (after the arm was teleported).
  void followHand(SimTK::State& state, std::size_t robot) const;

  // How many hands hold the object (its weight is shared among them by the controller).
  int holderCount(BodyIndex object) const;
  // Grips a held or off-centre object elastically at its current pose in the hand.
  void gripElastically(std::size_t robot, BodyIndex object, double width);

  // fixtures.cpp
  // A fixture link's frame in ground (URDF fixtures); nullopt when it has no such link.
  std::optional<SimTK::Transform> linkTransform(const SimTK::State& state, BodyIndex fixture,
                                                const std::string& link) const;
  std::optional<SimTK::Vec3> buttonPoint(const SimTK::State& state, BodyIndex fixture) const;
  // Engages a handle grip for a robot whose fingers close around a handle; true if one did.
  bool gripHandle(std::size_t robot, double width_before, double width_now);
  void releaseHandle(SimTK::State& state, std::size_t robot);
  void updateSwitches();  // the press rule, between steps
  void updateHeat(double dt);  // the heating rule: inside a switched-on appliance

  // liquids.cpp
  void addVessel(BodyIndex object, const model::SceneBody& body);
  void updateLiquids(double dt);  // the pour rule, between steps
};

// world_build.cpp
bool addRobot(World::Impl& world, BodyIndex index, const model::SceneBody& body,
              std::shared_ptr<const RobotModel> model, DiagnosticSink& diags);
bool addObject(World::Impl& world, BodyIndex index, const model::SceneBody& body,
               const std::string& name, DiagnosticSink& diags);
bool addFixture(World::Impl& world, BodyIndex index, const model::SceneBody& body,
                const std::string& name, DiagnosticSink& diags);
// Adds the URDF subtree below `link` under the built mobilized body `parent`: revolute → Pin,
// prismatic → Slider, fixed → Weld, with joint stops and damping. Records every link's
// mobilized body.
void addUrdfTree(World::Impl& world, const urdf::ModelInterface& model, const urdf::Link& link,
                 SimTK::MobilizedBody& parent,
                 std::map<std::string, SimTK::MobilizedBodyIndex>& link_mobods);
// fixtures.cpp: an articulated fixture from its URDF; the handle grips after every robot exists.
bool addUrdfFixture(World::Impl& world, BodyIndex index, const model::SceneBody& body,
                    std::shared_ptr<const RobotModel> model, DiagnosticSink& diags);
void addHandleGrips(World::Impl& world);
JointLimit jointLimitOf(const urdf::Joint& joint);
SimTK::Transform scenePose(const model::Pose& pose);
// The weld variants of one (robot, object) pair: the object's grasp frame (its z against the
// approach axis) at the TCP, at kGraspYawVariants yaws about the approach axis.
inline constexpr int kGraspYawVariants = 12;  // every 30 deg: a grasp snaps by at most 15 deg
SimTK::Transform graspFrameOnObject(const ObjectInstance& object);
SimTK::Transform graspFrameOnHand(double yaw);

// mobile_base.cpp: the base link's Planar mobilizer (for a robot whose URDF root is a planar
// joint), its initial pose in `state` once the model is realized, and the base controller force.
SimTK::MobilizedBody addMobileBase(World::Impl& world, RobotInstance& robot,
                                   const model::SceneBody& body,
                                   const SimTK::MassProperties& base_mass);
void initMobileBase(World::Impl& world, SimTK::State& state, RobotInstance& robot);
void addBaseController(World::Impl& world);

// Conversions between Simbody and Eigen.
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
Eigen::Isometry3d toEigen(const SimTK::Transform& X);
SimTK::Transform toSimTK(const Eigen::Isometry3d& X);

}  // namespace btgc::sim
