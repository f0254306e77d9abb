// Base motion for a mobile robot (declared in stdlib/std/household.btg): `move_base(r, p, yaw)`
// drives the base to the floor point p facing yaw, `navigate(r, place)` to a stand-off pose in
// front of a fixture, facing it. Both plan a path around the scene's fixtures (their footprints
// inflated by the robot's radius: a visibility graph over the inflated corners, shortest by
// Dijkstra) and drive it the way a differential drive can: turn on the spot, drive straight,
// turn, with trapezoidal speed profiles under the navigation limits. A hand gripping a handle
// lets go first; a held object is lifted clear of the surface it is on and brought in to 45 cm
// ahead of the base; the arm then holds still. Docs: docs/worlds.md,
// "Mobile base"; docs/decisions/012-mobile-base.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "runtime/arm/primitive.h"

namespace btgc::arm {

// Limits of the base motions. The Fetch's, robot_facts.md 2.3: navigation (move_base.yaml)
// max_vel_x 1.0 m/s, acc_lim_x 0.35 m/s², max_vel_theta 1.5 rad/s, acc_lim_theta 0.8 rad/s²;
// robot_radius 0.30 m (costmap_common.yaml).
struct BaseMotionOptions {
  double max_speed = 1.0;           // m/s
  double max_acceleration = 0.35;   // m/s²
  double max_turn_rate = 1.5;       // rad/s
  double max_turn_acceleration = 0.8;  // rad/s²
  double robot_radius = 0.30;       // m: the footprint the path keeps clear of fixtures
  double clearance = 0.05;          // m: between the footprint and a fixture at a stand-off
  // m from a hinged door's opening to the base's centre: the arm can then follow the handle
  // round to 90° (closer, the handle passes too near the base for a top-down hand).
  double door_standoff = 0.60;
  double carry_lift = 0.10;         // m: a held object is lifted this much before driving ...
  double carry_reach = 0.45;        // m: ... and carried this far ahead of the base's centre
  double position_tolerance = 0.01;   // m: arrived when this close ...
  double heading_tolerance = 0.02;    // rad ... this well turned ...
  double arrival_speed = 0.02;        // m/s ... and this slow
  double settle_time = 2.0;           // s after the profile ends
  double blocked_error = 0.2;         // m behind the setpoint: the base is blocked
};

// A fixture's footprint in the floor plane: a rectangle (centre, half extents, yaw).
struct Footprint {
  sim::BodyIndex body = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d half = Eigen::Vector2d::Zero();
  double yaw = 0;
};

// The footprints of every fixture's contact solids (tables, carcasses, doors where they are).
std::vector<Footprint> fixtureFootprints(const sim::World& world);

struct BasePath {
  bool ok = false;
  std::vector<Eigen::Vector2d> points;  // start, corners, goal
  double length = 0;
  std::string reason;  // when !ok
};

// The shortest path from start to goal whose every point stays `radius` clear of every
// footprint (corners are passed at a small margin beyond it), except of those the start already
// overlaps (the way out of them is free). Fails when the goal lies within `radius` of a
// footprint, or no path exists.
BasePath planBasePath(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                      const std::vector<Footprint>& obstacles, double radius);

// Where the base stands to work at `place`: in front of one of its sides (for a fixture with an
// opening, the side it opens to), `radius + clearance` from it, facing it; of the candidates
// with a path, the one with the shortest path (a small penalty for standing off the middle of
// the side). nullopt and *reason when none is reachable.
std::optional<sim::PlanarPose> standOffPose(const sim::World& world, sim::BodyIndex robot,
                                            sim::BodyIndex place,
                                            const BaseMotionOptions& options,
                                            std::string* reason);

// The torso height for working at `place` (its top; a container's interior floor): the
// shoulder a hand's length and 10 cm above it. Before clamping into the torso's range.
std::optional<double> torsoHeightFor(const sim::World& world, sim::BodyIndex robot,
                                     sim::BodyIndex place);

// The index among the robot's arm joints of its torso (the prismatic joint on the chain of a
// mobile robot); nullopt when it has none.
std::optional<int> torsoJoint(const sim::World& world, sim::BodyIndex robot);

// Puts x into the robot's hand as a drive leaves it carried (a trial's set-up of Holding(r, x)):
// the arm of a robot with a mobile base first takes the carry pose, its TCP carry_reach ahead
// of the base's centre and carry_lift above x's grasp point where x lies, the hand down and
// turned to the heading. An arm without a base, or one whose IK cannot take that pose, takes x
// where its hand is. (A Fetch's arm at zero stretches straight out: the book it held there
// stood in the cabinet it was to go into, and the first reach of the put was blocked.)
void placeInHandCarried(sim::World& world, sim::BodyIndex robot, sim::BodyIndex x,
                        const BaseMotionOptions& options = {});

std::unique_ptr<PrimitiveStep> makeMoveBase(sim::BodyIndex robot, const Eigen::Vector3d& point,
                                            double yaw, const BaseMotionOptions& options = {});
std::unique_ptr<PrimitiveStep> makeNavigate(sim::BodyIndex robot, sim::BodyIndex place,
                                            const BaseMotionOptions& options = {});

}  // namespace btgc::arm
