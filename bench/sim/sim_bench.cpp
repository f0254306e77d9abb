// Real-time factor (simulated seconds per wall-clock second) of the simulated world:
//   1. the Blocks tabletop (Panda, table, 4 blocks) with the arm moving between setpoints,
//   2. the same table and blocks (plus a 3-block stack) with no robot, at rest,
//   3. one scripted pick-and-place trial: pick block a, put it on block b, with the assisted grasp.
// The target is >= 10x real time, so that grounding can afford hundreds of trials.
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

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

  for (double accuracy : {1e-3, 1e-2}) {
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
    report(accuracy < 5e-3 ? "tabletop: Panda moving, 4 blocks"
                           : "  the same at accuracy 1e-2",
           *w, t);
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
