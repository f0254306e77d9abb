// The collision watch: the hand and the arm of a robot do not take part in contact (the World
// simulates objects and fixtures only), so a moving arm would sweep through a tower. While a hand
// motion runs, the watch tests the robot's collision geometry from its URDF — the hand and its
// fingers as boxes, the arm's links as capsules around their collision cylinders — against the
// scene's solids (World::solids) after every control tick, and names the first body the hand or
// the arm has entered deeper than a tolerance. The motion then stops with FAILURE.
//
// Not watched, so that the motions that are meant to touch can:
// - the object the hand holds (and any fixture whose handle it grips);
// - the body the motion is sent to: the one nearest its target, when within `target_margin`
//   (the object a grasp descends around, whose grasp point is the target; the door whose handle
//   the hand goes to; the fixture a press goes to; the support a held object is lowered onto;
//   the cabinet whose interior a held object is put in);
// - the object between the fingers when the motion starts (one just let go of, one about to be
//   grasped): the approach axis passes through it within the fingers' length;
// - fixtures, during a joint-space move (`fixtures` false): such a move is not planned around
//   obstacles, and from a far posture it may sweep through a cabinet the straight-line moves near
//   it never touch;
// - a solid the robot already overlaps when the motion starts (fingers closed through an object
//   they did not grasp must be able to move out of it).
// A solid within `support_gap` of the held object (the support it is lowered onto, a neighbour it
// touches) is watched with the looser `support_tolerance`: fingertips may reach below a flat
// object's bottom.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "runtime/sim/world.h"

namespace btgc::arm {

struct CollisionTolerances {
  double penetration = 0.005;        // m into a solid before the watch calls it a collision
  // The hand's own body (the link the TCP hangs off) is a box that rounds up a hand whose sides
  // slope in towards the fingers; grasping a block beside a two-block stack 10 cm away (Blocks)
  // puts the box's corner 17 mm into the stack where the real hand clears it.
  double palm_penetration = 0.02;
  double support_gap = 0.01;         // m between the held object and a support
  double support_tolerance = 0.015;  // m into a support of the held object
  double target_margin = 0.04;       // m from the motion's target to the body it is sent to
  bool arm_links = true;             // watch the arm's links too, not only the hand
  bool fixtures = true;              // watch fixtures too, not only free objects
};

struct Collision {
  sim::BodyIndex body = 0;  // the scene body hit
  std::string link;         // the robot link that hit it
  bool hand = true;         // the link is part of the hand (the TCP's link and what hangs off it)
  double depth = 0;         // m of penetration
  // "collision: the hand hit 'c' (7 mm deep)", "collision: the arm (panda_link5) hit 'shelf' ...".
  std::string describe(const sim::World& world) const;
};

class CollisionWatch {
 public:
  // The robot's collision geometry (boxes, cylinders and spheres of its URDF's moving links);
  // `target` is the TCP position the motion goes to (world frame), when it has one.
  CollisionWatch(const sim::World& world, sim::BodyIndex robot,
                 const std::optional<Eigen::Vector3d>& target,
                 const CollisionTolerances& tolerances = {});
  // The deepest collision now beyond its tolerance, if any.
  std::optional<Collision> check(const sim::World& world) const;
  // Every overlap of the robot with a solid now, whatever the tolerances and exclusions (tests).
  std::vector<Collision> overlaps(const sim::World& world) const;

  // A shape where it is now (world frame): a box, or a capsule (a sphere has a == b).
  struct Placed {
    bool box = true;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // box: centre and axes
    Eigen::Vector3d half = Eigen::Vector3d::Zero();          // box: half extents
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // capsule axis
    double radius = 0;                                       // capsule
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // of the bounding sphere
    double bound = 0;                                        // its radius
  };

 private:
  // A link frame of the URDF tree, listed parents first.
  struct Frame {
    int parent = -1;  // into frames_; -1: the robot's base
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // the joint's origin in the parent
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    enum class Motion { Fixed, Revolute, Prismatic } motion = Motion::Fixed;
    int arm_joint = -1;   // its value is q[arm_joint]
    bool finger = false;  // its value is half the gripper width
  };
  // One collision shape of a link.
  struct Part {
    int frame = 0;
    std::string link;
    bool hand = false;
    bool palm = false;  // the hand's own link (not a finger)
    bool box = true;  // else a capsule (a cylinder, or a sphere with half_length 0)
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    double radius = 0, half_length = 0;  // capsule along the shape's z
  };

  std::vector<Placed> placeParts(const sim::World& world) const;
  std::vector<Collision> collide(const sim::World& world, bool everything) const;

  sim::BodyIndex robot_;
  CollisionTolerances tolerances_;
  std::vector<Frame> frames_;
  std::vector<Part> parts_;
  std::vector<char> ignored_;         // per World::solids() index: excluded for this motion
  std::vector<double> start_depth_;  // per solid: how deep the robot was in it at the start
};

}  // namespace btgc::arm
