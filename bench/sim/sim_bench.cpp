// Real-time factor (simulated seconds per wall-clock second) of the simulated world:
//   1. the Blocks tabletop (Panda, table, 4 blocks) with the arm moving between setpoints,
//   2. the same table and blocks (plus a 3-block stack) with no robot, at rest,
//   3. one scripted pick-and-place trial: pick block a, put it on block b, with the assisted grasp,
//      once with scripted joint motions and once through the arm layer's primitives (with the
//      collision watch), and what one collision check costs,
//   4. the household worlds: a cabinet door pulled by its handle, two Pandas lifting a crate,
//      a carton pouring into a cup, and the Fetch driving to a table and reaching over it.
// The target is >= 10x real time, so that grounding can afford hundreds of trials.
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "runtime/arm/arm_run_context.h"
#include "runtime/arm/base_primitives.h"
#include "runtime/arm/collision_watch.h"
#include "runtime/arm/keypoints.h"
#include "runtime/arm/motion_primitives.h"
#include "runtime/sim/test_scenes.h"

namespace {

using btgc::sim::BodyIndex;
using btgc::sim::World;
using btgc::sim::testing::SceneBuilder;
namespace testing = btgc::sim::testing;

constexpr double kControlTick = 0.01;  // s, how often the arm layer updates the setpoint

// Wall time and this process's CPU time: on a shared machine the CPU time is the fairer measure.
struct Timing {
  double simulated = 0, wall = 0, cpu = 0;
};

Timing timed(World& world, const std::function<void()>& run) {
  double t0 = world.time();
  auto start = std::chrono::steady_clock::now();
  std::clock_t cpu_start = std::clock();
  run();
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return {world.time() - t0, wall, cpu};
}

void report(const std::string& name, const World& w, const Timing& t, const std::string& note = "") {
  btgc::sim::WorldStatistics s = w.statistics();
  std::printf("%-42s %6.2f %7.3f %7.3f %7.1fx %7.1fx %6ld %6ld  %s\n", name.c_str(), t.simulated,
              t.wall, t.cpu, t.simulated / t.wall, t.simulated / t.cpu, s.steps, s.attempts,
              note.c_str());
}

SceneBuilder blocksScene(bool with_robot) {
  SceneBuilder b;
  if (with_robot) b.robot("panda", {0, 0, 0});
  b.table();
  const char* names[] = {"a", "b", "c", "d"};
  for (int i = 0; i < 4; ++i) b.block(names[i], {0.45, -0.15 + 0.1 * i, 0.02});
  return b;
}

// Moves along a minimum-jerk path, updating the setpoint every control tick.
void move(World& w, BodyIndex robot, const Eigen::VectorXd& to, double duration) {
  Eigen::VectorXd from = w.setpoint(robot).q;
  for (double t = kControlTick; t <= duration + 1e-9; t += kControlTick) {
    w.setSetpoint(robot, testing::minimumJerk(from, to, t, duration));
    w.advance(kControlTick);
  }
}

void gripper(World& w, BodyIndex robot, double width, double duration) {
  w.setGripperCommand(robot, width);
  for (double t = 0; t < duration - 1e-9; t += kControlTick) w.advance(kControlTick);
}

}  // namespace

int main() {
  std::printf("%-42s %6s %7s %7s %8s %8s %6s %6s\n", "scene", "sim s", "wall s", "cpu s",
              "RTF wall", "RTF cpu", "steps", "tried");

  const double default_accuracy = btgc::sim::WorldOptions{}.accuracy;
  std::vector<double> accuracies{default_accuracy};
  for (double other : {1e-3, 1e-2})
    if (other != default_accuracy) accuracies.push_back(other);
  for (double accuracy : accuracies) {
    btgc::sim::WorldOptions options;
    options.accuracy = accuracy;
    auto w = testing::buildWorld(blocksScene(true), options);
    BodyIndex panda = *w->findBody("panda");
    w->setJointPositions(panda, testing::readyPose());
    std::vector<Eigen::VectorXd> poses = {testing::handDownAbove(0.45, -0.15, 0.15),
                                          testing::handDownAbove(0.45, 0.15, 0.10),
                                          testing::readyPose()};
    Timing t = timed(*w, [&] {
      for (int cycle = 0; cycle < 4; ++cycle)
        for (const Eigen::VectorXd& q : poses) move(*w, panda, q, 1.0);
    });
    char label[64];
    std::snprintf(label, sizeof label, "  the same at accuracy %g", accuracy);
    report(accuracy == default_accuracy ? "tabletop: Panda moving, 4 blocks" : label, *w, t);
  }

  {
    SceneBuilder b = blocksScene(false);
    b.block("s1", {0.7, 0, 0.02});
    b.block("s2", {0.7, 0, 0.06});
    b.block("s3", {0.7, 0, 0.10});
    auto w = testing::buildWorld(b);
    Timing t = timed(*w, [&] { w->advance(10.0); });
    report("contact only at rest: 4 blocks + 3-stack", *w, t);
  }

  {
    auto w = testing::buildWorld(blocksScene(true));
    BodyIndex panda = *w->findBody("panda"), a = *w->findBody("a"), b = *w->findBody("b");
    w->setJointPositions(panda, testing::readyPose());
    Eigen::Vector3d pa = w->pose(a).translation(), pb = w->pose(b).translation();
    Timing t = timed(*w, [&] {
      move(*w, panda, testing::handDownAbove(pa.x(), pa.y(), 0.12), 1.2);
      move(*w, panda, testing::handDownAbove(pa.x(), pa.y(), 0.02), 0.8);
      gripper(*w, panda, 0.0, 0.4);
      move(*w, panda, testing::handDownAbove(pa.x(), pa.y(), 0.14), 0.8);
      move(*w, panda, testing::handDownAbove(pb.x(), pb.y(), 0.14), 1.0);
      move(*w, panda, testing::handDownAbove(pb.x(), pb.y(), 0.065), 0.8);
      gripper(*w, panda, 0.08, 0.3);
      move(*w, panda, testing::handDownAbove(pb.x(), pb.y(), 0.16), 0.7);
    });
    Eigen::Vector3d end = w->pose(a).translation();
    bool on_b = false;
    for (const btgc::sim::Contact& c : w->contacts(a)) on_b = on_b || c.other == b;
    char note[160];
    std::snprintf(note, sizeof note, "a ends at (%.3f, %.3f, %.3f), %s b", end.x(), end.y(),
                  end.z(), on_b ? "resting on" : "NOT on");
    report("pick a, place on b (one trial)", *w, t, note);
  }
  {
    // The same trial through the arm layer's primitives (IK, planned lines, the collision watch
    // after every control tick), as a grounding trial runs it.
    auto w = testing::buildWorld(blocksScene(true));
    BodyIndex panda = *w->findBody("panda"), a = *w->findBody("a"), b = *w->findBody("b");
    w->setJointPositions(panda, testing::readyPose());
    SceneBuilder scene = blocksScene(true);
    const btgc::arm::EvaluationContext keypoints{*w, scene.domain, scene.scene};
    btgc::arm::ArmRunContext context;
    std::string failed;
    auto step = [&](std::unique_ptr<btgc::arm::PrimitiveStep> s) {
      if (!failed.empty()) return;
      btgc::arm::StepStatus status = s->start(*w, context);
      while (status == btgc::arm::StepStatus::Running) {
        w->advance(kControlTick);
        status = s->tick(*w, kControlTick);
      }
      if (status == btgc::arm::StepStatus::Failure) failed = s->outcome().reason;
    };
    std::string error;
    Timing t = timed(*w, [&] {
      using namespace btgc::arm;
      const Eigen::Vector3d grasp = *keypoint(keypoints, a, "grasp", &error);
      step(makeOpen(panda));
      step(makeReach(panda, above(grasp, 0.1), 0));
      step(makeReach(panda, grasp, 0));
      step(makeClose(panda));
      step(makeLift(panda, 0.1));
      const Eigen::Vector3d place = *placePoint(keypoints, a, b, &error);
      step(makeReach(panda, above(place, 0.1), 0));
      step(makeReach(panda, above(place, 0.005), 0));
      step(makeOpen(panda));
      step(makeRetreat(panda, 0.1));
    });
    bool on_b = false;
    for (const btgc::sim::Contact& c : w->contacts(a)) on_b = on_b || c.other == b;
    report("  the same through the primitives", *w, t,
           failed.empty() ? (on_b ? "resting on b" : "NOT on b") : "FAILED: " + failed);

    // What the collision watch costs: checks of the hand over the blocks.
    btgc::arm::CollisionWatch watch(*w, panda, std::nullopt);
    const int checks = 20000;
    int hits = 0;
    std::clock_t cpu_start = std::clock();
    for (int i = 0; i < checks; ++i) hits += watch.check(*w).has_value();
    double per_check = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC / checks;
    std::printf("  collision watch: %.1f us per check (%d hits), %.1f %% of the trial's CPU at one "
                "check per 10 ms\n",
                per_check * 1e6, hits, 100 * per_check * (t.simulated / kControlTick) / t.cpu);
  }
  // ---- the household worlds (docs/worlds.md)
  {
    // A cabinet on the table: the hand grips the door's handle and pulls it 8 cm round.
    SceneBuilder b;
    b.robot("panda", {0, 0, 0});
    b.table();
    BodyIndex cabinet = b.urdfFixture("cabinet", "cabinet.urdf", {0.62, 0, 0});
    auto w = testing::buildWorld(b);
    BodyIndex panda = *w->findBody("panda");
    const Eigen::Vector3d h = w->linkPose(cabinet, "handle")->translation();
    w->setJointPositions(panda, testing::handDownAbove(h.x(), h.y(), h.z()));
    Timing t = timed(*w, [&] {
      gripper(*w, panda, 0.0, 0.5);
      for (int k = 1; k <= 8; ++k)
        move(*w, panda, testing::handDownAbove(h.x() - 0.01 * k, h.y() - 0.002 * k, h.z()), 0.25);
      gripper(*w, panda, 0.08, 0.5);
      w->advance(1.0);
    });
    char note[120];
    std::snprintf(note, sizeof note, "door at %.0f deg",
                  w->articulation(cabinet)->position * 180 / M_PI);
    report("cabinet: Panda pulls the door by its handle", *w, t, note);
  }
  {
    // Two Pandas 1.2 m apart lift a 10 kg crate by its ends, 10 cm.
    SceneBuilder b;
    BodyIndex left = b.robot("left", {0, 0, 0});
    BodyIndex right = b.robot("right", {1.2, 0, 0}, M_PI);
    b.fixtureBox("table", {1.2, 1.0, 0.04}, {0.6, 0, -0.02});
    BodyIndex crate = b.box("crate", btgc::model::BodyRole::Object, {0.4, 0.06, 0.1}, {0.6, 0, 0.05}, 10);
    auto w = testing::buildWorld(b);
    for (BodyIndex r : {left, right}) w->setJointPositions(r, testing::handDownAt(0.45, 0.15));
    Timing t = timed(*w, [&] {
      auto both = [&](double z, double duration) {
        const Eigen::VectorXd from = w->setpoint(left).q, to = testing::handDownAt(0.45, z);
        for (double s = kControlTick; s <= duration + 1e-9; s += kControlTick) {
          for (BodyIndex r : {left, right})
            w->setSetpoint(r, testing::minimumJerk(from, to, s, duration));
          w->advance(kControlTick);
        }
      };
      both(0.07, 1.0);
      w->setGripperCommand(left, 0);
      w->setGripperCommand(right, 0);
      w->advance(0.6);
      both(0.17, 1.5);
      w->advance(1.0);
    });
    char note[120];
    std::snprintf(note, sizeof note, "crate centre at z = %.3f m",
                  w->pose(crate).translation().z());
    report("two Pandas lift a 10 kg crate together", *w, t, note);
  }
  {
    // A full carton lying on a pedestal pours into a cup below (the pour rule at work).
    SceneBuilder b;
    b.table();
    b.fixtureBox("pedestal", {0.10, 0.10, 0.12}, {0.43, 0, 0.06});
    BodyIndex cup = b.box("cup", btgc::model::BodyRole::Object, {0.06, 0.06, 0.08}, {0.51, 0, 0.04}, 0.05);
    b.keypoint(cup, "mouth", {0, 0, 0.04});
    BodyIndex carton = b.box("carton", btgc::model::BodyRole::Object, {0.06, 0.06, 0.08}, {0.45, 0.2, 0.04}, 0.05);
    b.keypoint(carton, "mouth", {0, 0, 0.04});
    auto w = testing::buildWorld(b);
    Eigen::Isometry3d lying = Eigen::Isometry3d::Identity();
    lying.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    lying.translation() = Eigen::Vector3d(0.45, 0, 0.15);
    w->setObjectPose(carton, lying);
    w->setLiquidVolume(carton, w->liquidCapacity(carton));
    Timing t = timed(*w, [&] { w->advance(4.0); });
    char note[120];
    std::snprintf(note, sizeof note, "cup %.0f %% full", 100 * w->liquidVolume(cup) / w->liquidCapacity(cup));
    report("pouring: a carton over a cup", *w, t, note);
  }
  {
    // The Fetch (stdlib/robots/fetch.urdf) drives 2.2 m from one table to another (navigate:
    // turn, drive, turn, the torso rising) and reaches down over the second table, through the
    // arm layer. For comparison with the Panda scenes above (issue 5: within a few times).
    SceneBuilder b;
    BodyIndex fetch = b.fetch("fetch", {0.35, 0, 0});
    b.fixtureBox("table", {0.6, 0.6, 0.04}, {1.0, 0, 0.70});
    BodyIndex other = b.fixtureBox("other_table", {0.6, 0.6, 0.04}, {1.0, 2.2, 0.70});
    b.block("book", {0.95, -0.12, 0.735}, 0.3, 0.03);
    auto w = testing::buildWorld(b);
    btgc::arm::ArmRunContext context;
    auto run = [&](btgc::arm::PrimitiveStep& step) {
      auto status = step.start(*w, context);
      while (status == btgc::arm::StepStatus::Running) {
        w->advance(kControlTick);
        status = step.tick(*w, kControlTick);
      }
      return status;
    };
    auto drive = btgc::arm::makeNavigate(fetch, other);
    auto reach = btgc::arm::makeReach(fetch, Eigen::Vector3d(1.0, 2.1, 0.85), 0);
    btgc::arm::StepStatus driven = btgc::arm::StepStatus::Failure, reached = driven;
    Timing t = timed(*w, [&] {
      driven = run(*drive);
      reached = run(*reach);
    });
    char note[120];
    std::snprintf(note, sizeof note, "navigate %s in %.1f s, reach %s",
                  btgc::arm::stepStatusName(driven), drive->outcome().duration,
                  btgc::arm::stepStatusName(reached));
    report("Fetch: navigate 2.2 m to a table, reach", *w, t, note);
  }
  {
    // What a grounding trial pays before it starts: building a world, or restoring a snapshot.
    const int repeats = 20;
    SceneBuilder scene = blocksScene(true);
    auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) testing::buildWorld(scene);
    double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto w = testing::buildWorld(scene);
    btgc::sim::WorldSnapshot snapshot = w->snapshot();
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) w->restore(snapshot);
    double restore = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("\nbuild the tabletop world (URDF load included): %.2f ms; restore a snapshot: %.3f ms\n",
                1e3 * build / repeats, 1e3 * restore / repeats);
  }
  return 0;
}
