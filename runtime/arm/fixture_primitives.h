// The steps that work articulated fixtures: swing a door along its arc, pull or push a drawer,
// press a button; and tilting a held vessel to pour (declared in stdlib/std/household.btg). Swing, pull and push need the hand to
// grip the fixture's handle (close on it first); they move the TCP along the path the
// articulation allows, orientation kept, and the fixture follows through the grip.
#pragma once

#include <memory>

#include "runtime/arm/primitive.h"

namespace btgc::arm {

// The TCP along the arc about the gripped fixture's hinge axis through `hinge` (the axis is the
// articulation's), by `angle` (> 0 opens, < 0 closes), in chords of 3 degrees.
std::unique_ptr<PrimitiveStep> makeSwing(sim::BodyIndex robot, const Eigen::Vector3d& hinge,
                                         double angle);
// The TCP by `distance` along the gripped drawer's slide: out (pull) or in (push).
std::unique_ptr<PrimitiveStep> makePull(sim::BodyIndex robot, double distance, bool out);
// The TCP in a straight line onto `target` (a button: the World toggles a switch whose button
// the TCP comes within 1.5 cm of), orientation kept.
std::unique_ptr<PrimitiveStep> makePress(sim::BodyIndex robot, const Eigen::Vector3d& target);

// The held object turned to `angle` from upright about a horizontal axis through its mouth (a
// vessel's `mouth`; else the TCP), its top leaning away from the robot for angle > 0; tilt(r, 0)
// brings it back upright. In chords of 3 degrees.
std::unique_ptr<PrimitiveStep> makeTilt(sim::BodyIndex robot, double angle);

}  // namespace btgc::arm
