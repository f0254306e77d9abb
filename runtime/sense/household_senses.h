// The senses of std/household.btg: doors and drawers open or closed, switches on or off, an
// object inside a container, liquid levels. Each is read from the physical state of the World
// (a joint's position, a switch's state, a pose within an interior box, a vessel's volume);
// docs/worlds.md states the thresholds. Private to runtime/sense.
#pragma once

#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"

namespace btgc::sense {

// Thresholds on the articulation's fraction of its range (0 = closed, 1 = fully open).
inline constexpr double kOpenFraction = 0.5;     // open at or beyond half of its range
inline constexpr double kClosedFraction = 0.05;  // closed within 5 % of its range
// Where realizers put a door or drawer: open, closed, and neither (ajar).
inline constexpr double kRealizedOpen = 0.8, kRealizedAjar = 0.25;
// A hinged door is set up open by a quarter turn, as the open_door policy leaves it (60° to
// 110°), or by a little more than half its range where that is more: at 80 % of a wall
// cabinet's 170° it stood at 136°, from which no close_door swing (at most 110°) shuts it.
inline constexpr double kRealizedDoorOpenAngle = 1.5707963267948966;  // rad

// An object is heated once it has spent this long inside a switched-on appliance.
inline constexpr double kHeatedAfter = 5.0;  // s

// The fraction of its range the fixture's articulation is open; nullopt without one.
std::optional<double> openFraction(const sim::World& world, BodyIndex fixture);
// x's centre lies in c's interior box and x is not held.
bool insideOf(const sim::World& world, BodyIndex x, BodyIndex c);

// inside, door_open, door_closed, switched_on, switched_off, liquid_full, liquid_half,
// liquid_empty, heated.
void addHouseholdSenses(SenseRegistry& registry);

}  // namespace btgc::sense
