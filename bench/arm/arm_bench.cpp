// Arm-layer benchmark.
//   1. IK: 200 random reachable Panda targets solved from the ready pose ("cold": the restarts
//      do the work), and a 20 cm path solved in 1 mm steps, each warm-started from the last.
//   2. Planning: a 10 cm straight-line descent (IK every cm + spline + timing).
//   3. One pick-and-place trial: std top_grasp(panda, a) then place_on(panda, a, b) through the
//      PolicyRunner in the Simbody world, at two control rates. Target: >= 10x real time.
#include <urdf_parser/urdf_parser.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "compiler/check/check.h"
#include "runtime/arm/policy_runner.h"

namespace {

using namespace btgc;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

arm::JointVector readyPose() {
  arm::JointVector q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

arm::KinematicChain pandaChain() {
  const std::string path = std::string(BTGC_SOURCE_ROOT) + "/stdlib/robots/panda.urdf";
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  std::string error;
  auto chain =
      model ? arm::KinematicChain::fromUrdf(*model, "panda_link0", "tcp", &error) : std::nullopt;
  if (!chain) throw std::runtime_error("cannot load the Panda chain: " + error);
  return *chain;
}

void benchIk(const arm::KinematicChain& chain) {
  std::mt19937_64 rng(42);
  int solved = 0, attempts = 0;
  double worst = 0;
  const int n = 200;
  const auto start = Clock::now();
  for (int k = 0; k < n; ++k) {
    arm::JointVector q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(chain.joints()[i].lower,
                                                    chain.joints()[i].upper)(rng);
    const auto one = Clock::now();
    arm::IkOptions options;
    options.seed = k;
    const arm::IkResult r = arm::solveIk(chain, chain.tipPose(q), readyPose(), options);
    worst = std::max(worst, seconds(one));
    solved += r.ok;
    attempts += r.attempts;
  }
  const double cold = seconds(start) / n;
  std::printf(
      "IK cold (random reachable targets, ready-pose seed): %d/%d solved, %.3f ms mean, "
      "%.3f ms worst, %.1f attempts mean\n",
      solved, n, cold * 1e3, worst * 1e3, static_cast<double>(attempts) / n);

  arm::JointVector q = readyPose();
  Eigen::Isometry3d target = chain.tipPose(q);
  int warm_ok = 0;
  const auto warm_start = Clock::now();
  for (int k = 0; k < 200; ++k) {
    target.translation() += Eigen::Vector3d(0.001, 0.0005, -0.0005);
    const arm::IkResult r = arm::solveIk(chain, target, q);
    warm_ok += r.ok;
    q = r.q;
  }
  std::printf("IK warm (1 mm steps along a path):                   %d/200 solved, %.4f ms mean\n",
              warm_ok, seconds(warm_start) / 200 * 1e3);

  arm::IkResult above = arm::solveIk(
      chain,
      [] {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.linear() = arm::topDownOrientation(0);
        p.translation() = Eigen::Vector3d(0.45, -0.1, 0.12);
        return p;
      }(),
      readyPose());
  Eigen::Isometry3d down = chain.tipPose(above.q);
  down.translation().z() -= 0.1;
  const auto plan_start = Clock::now();
  const int plans = 100;
  for (int k = 0; k < plans; ++k) arm::planStraightLine(chain, above.q, down);
  std::printf("straight-line plan, 10 cm descent (10 IK waypoints): %.3f ms\n",
              seconds(plan_start) / plans * 1e3);
}

const char* kScene = R"(domain arm_bench;
import "std/manipulation.btg";
scene table_top {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.15, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, -0.05, 0.02) mass 0.1kg;
  object c: block = box(4cm, 4cm, 4cm) at (0.45, 0.05, 0.02) mass 0.1kg;
  object d: block = box(4cm, 4cm, 4cm) at (0.45, 0.15, 0.02) mass 0.1kg;
}
)";

void benchTrial(double control_period) {
  RealFileSystem real;
  OverlayFileSystem fs(&real);
  fs.set("/virtual/arm_bench.btg", kScene);
  SourceMap sources;
  DiagnosticSink diagnostics;
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  auto domain = Check("/virtual/arm_bench.btg", fs, sources, options, diagnostics).domain;
  if (!domain) throw std::runtime_error("the bench scene does not check");
  const model::Scene& scene = domain->scenes.at(0);
  const auto build_start = Clock::now();
  sim::RobotModels robots = sim::loadSceneRobots(scene, fs, sources, diagnostics);
  auto world = sim::World::build(*domain, scene, robots, diagnostics);
  if (!world) throw std::runtime_error("the bench world does not build");
  const double build = seconds(build_start);
  const sim::BodyIndex panda = *world->findBody("panda"), a = *world->findBody("a"),
                       b = *world->findBody("b");
  world->setJointPositions(panda, readyPose());

  arm::ArmOptions arm_options;
  arm_options.control_period = control_period;
  const auto& grasp = domain->policies.at(*domain->findPolicy("top_grasp"));
  const auto& place = domain->policies.at(*domain->findPolicy("place_on"));
  // Drive the runners by hand so the arm layer's share of the wall time can be measured.
  double in_arm = 0;
  auto drive = [&](arm::PolicyRunner& runner) -> const arm::PolicyReport& {
    auto tick_start = Clock::now();
    runner.start(*world);
    in_arm += seconds(tick_start);
    while (runner.status() == arm::StepStatus::Running && world->time() < 120) {
      world->advance(control_period);
      tick_start = Clock::now();
      runner.tick(*world, control_period);
      in_arm += seconds(tick_start);
    }
    return runner.report();
  };
  const double t0 = world->time();
  const auto start = Clock::now();
  arm::PolicyRunner pick(*domain, scene, grasp, {{panda, a}, {}}, arm::standardPrimitives(),
                         arm_options);
  const arm::PolicyReport& picked = drive(pick);
  arm::PolicyRunner put(*domain, scene, place, {{panda, a, b}, {}}, arm::standardPrimitives(),
                        arm_options);
  const arm::PolicyReport& placed = drive(put);
  const double wall = seconds(start), simulated = world->time() - t0;
  const Eigen::Vector3d pa = world->pose(a).translation(), pb = world->pose(b).translation();
  std::printf(
      "pick-and-place trial at %3.0f Hz control: %s/%s, %.2f s simulated in %.3f s wall "
      "= %.1fx real time (arm layer %.1f%% of it; world build %.3f s); a rests %.1f mm off "
      "b's centre, %.1f mm above its top\n",
      1 / control_period, arm::stepStatusName(picked.status), arm::stepStatusName(placed.status),
      simulated, wall, simulated / wall, 100 * in_arm / wall, build,
      (pa - pb).head<2>().norm() * 1e3, (pa.z() - pb.z() - 0.04) * 1e3);
}

}  // namespace

int main() {
  const arm::KinematicChain chain = pandaChain();
  benchIk(chain);
  benchTrial(0.005);
  benchTrial(0.01);
  return 0;
}
