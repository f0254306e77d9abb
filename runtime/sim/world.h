// The simulated physical world of one run or trial: a Simbody multibody system built from a
// model::Scene. It owns physics only — poses, velocities, joint values, contacts, welds — and no
// symbolic state: predicates are sensed from it (runtime/sense), motions are commanded through
// joint setpoints (runtime/arm).
//
// Frames and units (SI throughout: m, rad, kg, s, N, N·m):
// - World frame: z up, gravity -9.81 along z. The floor is a plane at floorHeight(): the lower of
//   z = 0 and the lowest bottom face of any scene body. Everything that falls lands on it.
// - Body poses (pose()) are the pose of the body's own frame in the world. For boxes, cylinders
//   and spheres that frame sits at the geometric centre (cylinder axis = body z); for a region,
//   at the centre of the marked area; for a robot, at its URDF root link. The scene's Pose
//   (position + yaw about z) is the initial value.
// - A robot's arm joints (jointNames()) are the moving URDF joints from the root link to the TCP
//   link, in chain order; q, qdot and setpoints are in that order. tcpPose() is the TCP link's
//   frame in the world (for the Panda: z along the approach direction, fingers open along y).
// - Gripper width is the distance between the two fingers (sum of the finger joint values).
// - BodyIndex is the index of the body in model::Scene::bodies (= TaskSet::objects[i].scene_body).
//   Functions given an index of the wrong role (e.g. q() of an object) throw std::invalid_argument.
//
// Time advances only through advance()/settle(). The controller (joint PD + gravity, Coriolis and
// payload compensation, torques clamped at the URDF effort limits) runs inside the physics; the
// arm layer updates the setpoint once per control tick. Grasping is assisted: when the gripper
// closes on an object whose centre lies between the fingers (and that fits the opening), the
// object is welded to the hand; commanding the gripper open again releases it. A hand that
// closes on an object another hand holds, or on a box away from its centre, grips it elastically
// where it is in the hand (runtime/sim/grip_force.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/model/domain.h"
#include "runtime/sim/robot_model.h"

namespace btgc::sim {

using BodyIndex = std::uint32_t;                    // into model::Scene::bodies
inline constexpr BodyIndex kFloor = ~BodyIndex{0} - 1;  // the floor plane (not a scene body)

struct WorldOptions {
  double accuracy = 1e-3;            // integrator (SemiExplicitEuler2) relative accuracy
  double contact_stiffness = 2e4;    // N/m per contact point
  double contact_dissipation = 30;   // s/m, Hunt–Crossley
  double friction = 0.6;             // Coulomb coefficient (stiction and sliding)
  double gravity = 9.81;             // m/s², along -z
};

struct JointLimit {
  double lower = 0, upper = 0;  // rad (revolute) or m (prismatic)
  double max_velocity = 0;      // rad/s or m/s
  double max_effort = 0;        // N·m or N: the controller's torque clamp
};

// What the arm layer asks the controller to track. qddot may be left empty (= zero); when given it
// adds the inverse-dynamics feed-forward M(q)·qddot.
struct JointSetpoint {
  Eigen::VectorXd q, qdot, qddot;
};

struct BodyVelocity {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // of the body frame's origin, world frame
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // world frame
};

// Everything one body touches, summed per other body (for the senses: what does x rest on?).
struct Contact {
  BodyIndex other = kFloor;      // a scene body or kFloor
  int points = 0;                // contact points (box corners) involved
  double normal_force = 0;       // N, total, from the elastic contact model (0 for mere touching)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, from `other` into this body
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();   // mean contact point, world frame
  double max_depth = 0;          // deepest penetration, m (negative: a gap within tolerance)
};

// A mobile base's pose in the floor plane, world frame: position and heading (yaw about z). As a
// velocity or acceleration: the time derivatives of the three.
struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};

// What a mobile base's controller tracks (docs/worlds.md, "Mobile base").
struct BaseSetpoint {
  PlanarPose pose, velocity, acceleration;
};

// A copy of the whole physical state (bodies, joints, setpoints, grasps, time). Cheap to copy;
// valid only for the World it came from.
class WorldSnapshot {
 public:
  double time() const;

 private:
  friend class World;
  struct Data;
  std::shared_ptr<const Data> data_;
};

// Integrator effort so far (for benchmarks and tuning).
struct WorldStatistics {
  long steps = 0;           // accepted integrator steps
  long attempts = 0;        // attempted steps, including rejected ones
  long restarts = 0;        // integrator re-initialisations (grasps, releases, teleports)
  long realizations = 0;    // evaluations of the forces and accelerations
};

class World {
 public:
  // Builds the world. `robots` must hold the model of every robot's urdf_path (loadSceneRobots).
  // Returns null after reporting diagnostics (E06x) for a scene the world cannot simulate.
  static std::unique_ptr<World> build(const model::Domain& domain, const model::Scene& scene,
                                      const RobotModels& robots, DiagnosticSink& diags,
                                      const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // ---- bodies of the scene
  std::size_t bodyCount() const;
  std::optional<BodyIndex> findBody(std::string_view name) const;
  const std::string& name(BodyIndex body) const;    // "floor" for kFloor
  model::BodyRole role(BodyIndex body) const;
  const model::Shape& shape(BodyIndex body) const;
  double mass(BodyIndex body) const;                // objects; 0 for fixtures and robots
  std::vector<BodyIndex> bodies(model::BodyRole role) const;
  double floorHeight() const;

  // ---- time
  double time() const;
  void advance(double dt);        // simulates dt seconds (dt > 0)
  void settle(double seconds);    // arms hold their setpoint positions (qdot, qddot := 0)

  // ---- robots
  const RobotModel& robotModel(BodyIndex robot) const;
  Eigen::Isometry3d basePose(BodyIndex robot) const;
  const std::vector<std::string>& jointNames(BodyIndex robot) const;
  const std::vector<JointLimit>& jointLimits(BodyIndex robot) const;
  Eigen::VectorXd q(BodyIndex robot) const;
  Eigen::VectorXd qdot(BodyIndex robot) const;
  void setSetpoint(BodyIndex robot, const JointSetpoint& setpoint);
  const JointSetpoint& setpoint(BodyIndex robot) const;
  // The torques the controller applied at the last evaluation, after clamping at the limits.
  Eigen::VectorXd jointTorques(BodyIndex robot) const;
  Eigen::Isometry3d tcpPose(BodyIndex robot) const;

  void setGripperCommand(BodyIndex robot, double width);  // clamped to [0, gripperMaxWidth]
  double gripperCommand(BodyIndex robot) const;
  double gripperWidth(BodyIndex robot) const;             // measured
  double gripperMaxWidth(BodyIndex robot) const;
  std::optional<BodyIndex> heldObject(BodyIndex robot) const;
  // Marks the robot's held object to be let go in the instant another hand grips it (a
  // handover: the grip moves from one hand to the other with no moment in which both hold it).
  void releaseWhenTaken(BodyIndex robot);

  // ---- mobile bases (a URDF whose root frame moves its base link through a planar joint).
  // basePose() is then the base link's current pose. The base is driven by its own controller:
  // a force-limited PD on (x, y, yaw) with the drive force along the heading limited by the
  // wheel torques, the side force by friction, the turning torque by the wheels' lever.
  bool hasMobileBase(BodyIndex robot) const;
  PlanarPose basePlanarPose(BodyIndex robot) const;      // throws for a robot without one
  PlanarPose basePlanarVelocity(BodyIndex robot) const;
  void setBaseSetpoint(BodyIndex robot, const BaseSetpoint& setpoint);
  const BaseSetpoint& baseSetpoint(BodyIndex robot) const;
  // Teleports the base (scenario set-up): at rest there, holding it; a held object follows.
  void setBasePose(BodyIndex robot, const PlanarPose& pose);

  // ---- objects (free bodies); pose() also answers for fixtures, robots (base) and regions
  Eigen::Isometry3d pose(BodyIndex body) const;
  BodyVelocity velocity(BodyIndex object) const;
  // The point of the object that is welded to the TCP when grasped, in the object's frame: the
  // scene's `grasp` keypoint if declared, else the centre.
  Eigen::Vector3d graspPoint(BodyIndex object) const;
  // The robot holding it (the first, when two hands hold it: heldObject(robot) tells each).
  std::optional<BodyIndex> holder(BodyIndex object) const;
  // Contacts of an object with everything else (points within `tolerance` of touching count).
  std::vector<Contact> contacts(BodyIndex object, double tolerance = 0.5e-3) const;
  // The solids contact is computed with, where they are now (for the arm layer's collision
  // watch): each object's box, sphere or cylinder (as its bounding box, as contact treats it),
  // each fixture box and each collision box of an articulated fixture's links. Not the floor.
  struct Solid {
    BodyIndex body = 0;
    bool sphere = false;  // else a box
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and axes, world frame
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // a sphere: its radius in x
  };
  std::vector<Solid> solids() const;

  // ---- scenario set-up (teleports: no dynamics; call between runs or before one starts)
  void setObjectPose(BodyIndex object, const Eigen::Isometry3d& pose);  // zero velocity; unwelds
  // Arm to q (zero velocity), setpoint := q; a held object follows the hand.
  void setJointPositions(BodyIndex robot, const Eigen::VectorXd& q);
  // Moves the object onto the hand's grasp frame (its graspPoint at the TCP, its z axis against
  // the approach direction, yaw `yaw` about the approach axis), closes the fingers on it and welds.
  void placeInHand(BodyIndex robot, BodyIndex object, double yaw = 0);
  // Grips the object where it is relative to the hand (its pose and the arm's are set first):
  // the fingers closed on its width, held elastically, as a hand closing on an object another
  // hand holds grips it. Two hands carrying one object are set up this way.
  void gripWhereItIs(BodyIndex robot, BodyIndex object);

  // ---- articulated fixtures (URDF fixtures: docs/worlds.md) and switches
  struct Articulation {
    std::string joint;             // the URDF joint
    bool revolute = true;          // else prismatic
    double position = 0, lower = 0, upper = 0;  // rad or m; `lower` is closed
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     // world frame; + opens
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();    // a point on the axis, world frame
  };
  // The joint that opens the fixture (its first moving URDF joint); nullopt when none.
  std::optional<Articulation> articulation(BodyIndex fixture) const;
  // Teleports the articulation to `position` (clamped into its limits), at rest; releases any
  // hand gripping the fixture's handle.
  void setArticulation(BodyIndex fixture, double position);
  // A URDF fixture link's frame in the world (`handle`, `hinge`, `opening`, ...).
  std::optional<Eigen::Isometry3d> linkPose(BodyIndex fixture, std::string_view link) const;
  // The fixture's interior: the box of its `inside` link (centre pose, half extents).
  struct Interior {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  };
  std::optional<Interior> interior(BodyIndex fixture) const;
  // The fixture whose handle the robot's hand grips (closing the gripper on a handle).
  std::optional<BodyIndex> heldHandle(BodyIndex robot) const;
  // Switches: fixtures with a `button` (URDF link or scene keypoint). A TCP coming to rest
  // within 1.5 cm of the button (slower than 5 cm/s) toggles it; it toggles again only after
  // the TCP has left that zone.
  bool hasSwitch(BodyIndex fixture) const;
  bool switchedOn(BodyIndex fixture) const;       // false for a fixture without a switch
  void setSwitchedOn(BodyIndex fixture, bool on);  // scenario set-up
  std::optional<Eigen::Vector3d> buttonPoint(BodyIndex fixture) const;
  // Whether a body of outline radius `radius` (seen from above) standing with its centre over
  // `centre` leaves the fixture's button free: its outline stays out of the press zone, so the
  // hand that sets it down or picks it up there never presses the switch. Spots for objects on
  // a fixture (set-ups, place_point) keep buttons free. True for a fixture without a switch.
  bool keepsButtonFree(BodyIndex fixture, const Eigen::Vector3d& centre, double radius) const;
  // Heating: every second an object's centre spends in the interior of a fixture whose switch
  // is on (an oven, a microwave) adds one second to its heat.
  double heat(BodyIndex object) const;             // s
  void setHeat(BodyIndex object, double seconds);  // scenario set-up

  // ---- liquids (objects with a `mouth` keypoint are vessels; docs/worlds.md)
  // A vessel tilted by θ from upright keeps at most capacity·(1 − θ/180°) and pours the rest
  // out of its mouth at up to a quarter of its capacity per second; what pours lands in the
  // vessel whose mouth is below (within its radius horizontally, up to 30 cm down), else spills.
  bool isVessel(BodyIndex object) const;
  double liquidCapacity(BodyIndex vessel) const;  // m³ (0 for a non-vessel)
  double liquidVolume(BodyIndex vessel) const;    // m³
  void setLiquidVolume(BodyIndex vessel, double volume);  // clamped to [0, capacity]
  std::optional<Eigen::Vector3d> mouthPoint(BodyIndex vessel) const;  // world frame
  double spilledVolume() const;                   // m³ poured onto nothing so far

  WorldStatistics statistics() const;

  // ---- snapshots
  WorldSnapshot snapshot() const;
  void restore(const WorldSnapshot& snapshot);

  struct Impl;  // defined in runtime/sim/world_impl.h, for runtime/sim's own files only

 private:
  explicit World(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace btgc::sim
