// The tests and realizers of the standard senses, shared between standard_senses.cpp (the
// registry) and standard_realizers.cpp. Private to runtime/sense.
#pragma once

#include <vector>

#include "runtime/sense/realize.h"
#include "runtime/sense/sense.h"

namespace btgc::sense {

bool atRest(const sim::World& world, BodyIndex x, const SenseTolerances& tol);
bool restingOn(const sim::World& world, BodyIndex x, BodyIndex s, const SenseTolerances& tol);
bool nothingOn(const sim::World& world, BodyIndex s, const SenseTolerances& tol);
bool inReach(const sim::World& world, BodyIndex r, BodyIndex x, const SenseTolerances& tol);
// The free objects that keep s from being clear (nothing_on's criterion).
std::vector<BodyIndex> objectsOn(const sim::World& world, BodyIndex s, const SenseTolerances& tol);

bool realizeGrasped(RealizeContext& ctx, const SenseArgs& args, bool value);
bool realizeGripperEmpty(RealizeContext& ctx, const SenseArgs& args, bool value);
bool realizeRestingOn(RealizeContext& ctx, const SenseArgs& args, bool value);
bool realizeNothingOn(RealizeContext& ctx, const SenseArgs& args, bool value);
bool realizeInReach(RealizeContext& ctx, const SenseArgs& args, bool value);
bool realizeNear(RealizeContext& ctx, const SenseArgs& args, bool value);

}  // namespace btgc::sense
