// The World's public face of articulated fixtures and switches (the mechanics: fixtures.cpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/sim/bins.h"
#include "runtime/sim/contact_force.h"
#include "runtime/sim/world_impl.h"

namespace btgc::sim {
namespace {

const FixtureInstance* fixtureOf(const World::Impl& w, BodyIndex body) {
  auto found = w.fixtures.find(body);
  return found == w.fixtures.end() ? nullptr : &found->second;
}

}  // namespace

std::optional<World::Articulation> World::articulation(BodyIndex fixture) const {
  const FixtureInstance* f = fixtureOf(*impl_, fixture);
  if (!f || !f->articulation.isValid()) return std::nullopt;
  const SimTK::State& s = impl_->state();
  const SimTK::MobilizedBody& body = impl_->matter.getMobilizedBody(f->articulation);
  // The mobilizer's inboard frame: Pin turns about its z, Slider moves along its x.
  SimTK::Transform X_GF = body.getParentMobilizedBody().getBodyTransform(s) * body.getInboardFrame(s);
  Articulation out;
  out.joint = f->articulation_joint;
  out.revolute = f->articulation_revolute;
  out.position = body.getOneQ(s, 0);
  out.lower = f->articulation_limit.lower;
  out.upper = f->articulation_limit.upper;
  const SimTK::Vec3 axis = out.revolute ? SimTK::Vec3(X_GF.R().z()) : SimTK::Vec3(X_GF.R().x());
  out.axis = toEigen(axis);
  out.origin = toEigen(X_GF.p());
  return out;
}

void World::setArticulation(BodyIndex fixture, double position) {
  Impl& w = *impl_;
  const FixtureInstance* f = fixtureOf(w, fixture);
  if (!f || !f->articulation.isValid())
    throw std::invalid_argument("'" + name(fixture) + "' has no articulated part");
  SimTK::State s = w.state();
  for (std::size_t r = 0; r < w.robots.size(); ++r)
    if (auto g = w.robots[r].control.held_handle; g && w.handle_grips[*g].fixture == fixture)
      w.releaseHandle(s, r);
  const SimTK::MobilizedBody& body = w.matter.getMobilizedBody(f->articulation);
  body.setOneQ(s, 0, std::clamp(position, f->articulation_limit.lower, f->articulation_limit.upper));
  body.setOneU(s, 0, 0);
  w.contact->clearAnchors(s);
  w.reinitialize(s);
}

std::optional<Eigen::Isometry3d> World::linkPose(BodyIndex fixture, std::string_view link) const {
  if (auto X = impl_->linkTransform(impl_->state(), fixture, std::string(link))) return toEigen(*X);
  return std::nullopt;
}

std::optional<World::Interior> World::interior(BodyIndex fixture) const {
  if (fixture < impl_->bodies.size() && isBin(impl_->bodies[fixture].shape)) {
    Interior in = binInterior(impl_->bodies[fixture].shape);  // in the bin's frame: move it along
    in.pose = pose(fixture) * in.pose;
    return in;
  }
  const FixtureInstance* f = fixtureOf(*impl_, fixture);
  if (!f || !f->interior) return std::nullopt;
  auto X = impl_->linkTransform(impl_->state(), fixture, f->interior->first);
  if (!X) return std::nullopt;
  return Interior{toEigen(*X), toEigen(f->interior->second)};
}

std::optional<BodyIndex> World::heldHandle(BodyIndex robot) const {
  const RobotInstance& r = impl_->robot(robot);
  if (!r.control.held_handle) return std::nullopt;
  return impl_->handle_grips[*r.control.held_handle].fixture;
}

bool World::hasSwitch(BodyIndex fixture) const { return impl_->switches.count(fixture) > 0; }

bool World::switchedOn(BodyIndex fixture) const {
  auto found = impl_->switches.find(fixture);
  return found != impl_->switches.end() && found->second.switched_on;
}

void World::setSwitchedOn(BodyIndex fixture, bool on) {
  auto found = impl_->switches.find(fixture);
  if (found == impl_->switches.end())
    throw std::invalid_argument("'" + name(fixture) + "' has no switch");
  found->second.switched_on = on;
}

std::optional<Eigen::Vector3d> World::buttonPoint(BodyIndex fixture) const {
  if (auto p = impl_->buttonPoint(impl_->state(), fixture)) return toEigen(*p);
  return std::nullopt;
}

bool World::keepsButtonFree(BodyIndex fixture, const Eigen::Vector3d& centre,
                            double radius) const {
  const std::optional<Eigen::Vector3d> button = buttonPoint(fixture);
  if (!button) return true;
  return std::hypot(button->x() - centre.x(), button->y() - centre.y()) >
         radius + kPressRadius + kButtonClearance;
}

double World::heat(BodyIndex object) const {
  auto found = impl_->heat.find(object);
  return found == impl_->heat.end() ? 0.0 : found->second;
}

void World::setHeat(BodyIndex object, double seconds) {
  impl_->object(object);  // checks the role
  impl_->heat[object] = std::max(seconds, 0.0);
}

}  // namespace btgc::sim
