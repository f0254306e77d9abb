// The two-arm steps of stdlib/std/dual_arm.btg: hand_over, grip_end, lift_together, place_together. Each is
// a fixed sequence of stages; a stage runs one step per arm at the same time (both lifts start
// together and, being straight lines of the same length, take the same time). The grips these
// rely on are the World's: a hand closing on an object another hand holds, or on a crate away
// from its middle, grips it where it is (elastic grip).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/arm/primitive.h"

namespace btgc::arm {

// `from` (holding x) presents x in the middle between the two arms with x's free end towards
// `to`; `to` grips that end from above and `from` lets go in the same instant (World::
// releaseWhenTaken: no moment in which both hold it); `from` opens and backs off.
std::unique_ptr<PrimitiveStep> makeHandOver(sim::BodyIndex from, sim::BodyIndex to,
                                            sim::BodyIndex x);
// The arm grips x near the end towards its base, where x stands, and does not lift it: the first
// hand on something one arm cannot carry.
std::unique_ptr<PrimitiveStep> makeGripEnd(sim::BodyIndex r, sim::BodyIndex x);
// Both arms grip x near its two ends (along its longest horizontal axis), then lift together.
std::unique_ptr<PrimitiveStep> makeLiftTogether(sim::BodyIndex a, sim::BodyIndex b,
                                                sim::BodyIndex x, double height);
// Both arms (holding x) carry it over s, lower it onto s's top and let go.
std::unique_ptr<PrimitiveStep> makePlaceTogether(sim::BodyIndex a, sim::BodyIndex b,
                                                 sim::BodyIndex x, sim::BodyIndex s);

// Scenario set-up (teleports, no dynamics): x raised by `lift` from where it is, and each hand's
// arm put by inverse kinematics where lift_together grips x, near the end towards its base,
// gripping it there — the state two arms carrying x are in. False with *reason when an arm
// cannot reach its grip.
bool setUpCarriedTogether(sim::World& world, const std::vector<sim::BodyIndex>& hands,
                          sim::BodyIndex x, double lift, std::string* reason);

}  // namespace btgc::arm
