// Trials in the real simulation, and Blocks and Cover grounded from holes with them.
#include "runtime/trial/sim_trial_runner.h"

#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "compiler/ground/consistency.h"
#include "compiler/ground/ground.h"
#include "compiler/ground/report.h"
#include "compiler/ground/testing/ground_test_util.h"
#include "runtime/arm/arm_run_context.h"

namespace btgc::trial {
namespace {

using ground::State;
using ground::TrialRequest;
using ground::TrialResult;

struct Sim {
  std::shared_ptr<const model::Domain> domain;
  SourceMap sources;
  std::unique_ptr<SimTrialRunner> runner;

  explicit Sim(const std::string& text) : domain(ground::testing::checkText(text)) {
    RealFileSystem fs;
    DiagnosticSink diags;
    runner = SimTrialRunner::create(*domain, fs, sources, diags);
    REQUIRE(runner);
  }
  model::ObjectIndex object(const std::string& name) const {
    return *domain->task_sets[0].findObject(domain->symbols.find(name));
  }
  model::GroundLiteral literal(const std::string& pred, std::vector<std::string> args,
                               bool negated = false) const {
    model::GroundLiteral l;
    l.predicate = *domain->findPredicate(pred);
    for (const std::string& a : args) l.args.push_back(object(a));
    l.negated = negated;
    return l;
  }
  ground::Atom atom(const std::string& pred, std::vector<std::string> args) const {
    return ground::toAtom(literal(pred, std::move(args)));
  }
  std::vector<model::PredicateId> closed() const {
    std::vector<model::PredicateId> out;
    for (model::PredicateId p = 0; p < domain->predicates.size(); ++p)
      if (runner->senses(p) && domain->nameOf(domain->predicates[p].name) != "InReach")
        out.push_back(p);
    return out;
  }
};

const char* kHoles = R"(
action Pick(r: arm, x: block, s: surface) { pre: ?; add: ?; del: ?; policy: top_grasp; }
action Stack(r: arm, x: block, s: block) { pre: ?; add: ?; del: ?; policy: place_on; }
)";

TEST_CASE("a grasp from the Blocks initial state ends with the block in the hand") {
  Sim sim(ground::testing::blocksWith(kHoles));
  TrialRequest r;
  r.policy = *sim.domain->findPolicy("top_grasp");
  r.objects = {sim.object("panda"), sim.object("b")};
  for (const model::GroundLiteral& l : sim.domain->task_sets[0].init) r.start.push_back(l);
  r.randomize_others = false;
  r.closed = sim.closed();
  r.seed = 3;
  TrialResult t = sim.runner->run(r);
  INFO(t.failure_reason);
  for (const std::string& p : t.problems) INFO(p);
  REQUIRE(t.realized);
  CHECK(t.start.holds(sim.atom("On", {"b", "table"})));
  CHECK(t.policy_succeeded);
  CHECK(t.end.holds(sim.atom("Holding", {"panda", "b"})));
  CHECK_FALSE(t.end.holds(sim.atom("On", {"b", "table"})));
  CHECK_FALSE(t.end.holds(sim.atom("HandEmpty", {"panda"})));
}

// A tree re-checks the preconditions of the running action every tick. The trial watches at
// the same rate: pick_and_place empties no hand, but its grasp makes HandEmpty(panda) false
// long before the block rests on its place, so a Put requiring an empty hand is halted by its
// own policy, and the judge says so even though start and end fit the model.
TEST_CASE("a trial sees the precondition its own policy breaks while running") {
  Sim sim(ground::testing::coverWith(R"(
policy pick_and_place(r: arm, x: movable, s: surface) {
  open(r);
  reach(r, x.grasp, 0deg);
  close(r);
  reach(r, above(place_point(x, s), 2cm), 0deg);
  open(r);
  retreat(r, 10cm);
}
action Put(r: arm, x: block, s: place) {
  pre: HandEmpty(r), Clear(x), Clear(s);
  add: On(x, s);
  del: Clear(s);
  policy: pick_and_place;
}
)"));
  TrialRequest r;
  r.policy = *sim.domain->findPolicy("pick_and_place");
  r.objects = {sim.object("panda"), sim.object("a"), sim.object("place_a")};
  for (const model::GroundLiteral& l : sim.domain->task_sets[0].init) r.start.push_back(l);
  r.randomize_others = false;
  r.closed = sim.closed();
  r.seed = 5;
  TrialResult t = sim.runner->run(r);
  INFO(t.failure_reason);
  REQUIRE(t.realized);
  REQUIRE(t.policy_succeeded);
  REQUIRE(t.end.holds(sim.atom("On", {"a", "place_a"})));
  CHECK(t.end.holds(sim.atom("HandEmpty", {"panda"})));
  auto at = [](const std::vector<std::pair<ground::Atom, double>>& times, const ground::Atom& a) {
    for (const auto& [atom, time] : times)
      if (atom == a) return time;
    return -1.0;
  };
  const double emptied = at(t.first_false, sim.atom("HandEmpty", {"panda"}));
  const double placed = at(t.first_true, sim.atom("On", {"a", "place_a"}));
  REQUIRE(emptied > 0);
  REQUIRE(placed > 0);
  CHECK(emptied < placed);

  ground::TrialRecord record;
  record.binding = r.objects;
  record.result = t;
  const model::ActionSchema& put = sim.domain->actions.at(*sim.domain->findAction("Put"));
  ground::ActionModel model{put.pre.literals, put.add.literals, put.del.literals};
  const ground::TrialVerdict verdict =
      ground::judge(*sim.domain, put, model, record, [](std::uint32_t, const ground::Atom&) { return true; });
  std::string unmet;
  for (const model::GroundLiteral& l : verdict.unmet)
    unmet += sim.domain->toString(l, sim.domain->task_sets[0]) + " ";
  INFO(unmet);
  CHECK(verdict.unmet.empty());  // start and end fit
  REQUIRE(verdict.interrupted.size() == 1);
  CHECK(verdict.interrupted.front() == sim.atom("HandEmpty", {"panda"}));
  CHECK_FALSE(verdict.consistent);
}

TEST_CASE("a random scenario keeps the requested literals and varies the rest") {
  Sim sim(ground::testing::blocksWith(kHoles));
  std::set<std::vector<ground::Atom>> seen;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    TrialRequest r;
    r.start = {sim.literal("Holding", {"panda", "a"}), sim.literal("Clear", {"c"})};
    r.randomize_others = true;
    r.seed = seed;
    TrialResult t = sim.runner->run(r);
    for (const std::string& p : t.problems) INFO(p);
    REQUIRE(t.realized);
    CHECK(t.start.holds(sim.atom("Holding", {"panda", "a"})));
    CHECK(t.start.holds(sim.atom("Clear", {"c"})));
    seen.insert(t.start.atoms());
  }
  CHECK(seen.size() >= 2);
}

TEST_CASE("the same request and seed give the same trial") {
  Sim sim(ground::testing::blocksWith(kHoles));
  TrialRequest r;
  r.policy = *sim.domain->findPolicy("place_on");
  r.objects = {sim.object("panda"), sim.object("a"), sim.object("c")};
  r.start = {sim.literal("Holding", {"panda", "a"}), sim.literal("Clear", {"c"})};
  r.seed = 11;
  TrialResult one = sim.runner->run(r), two = sim.runner->run(r);
  CHECK(one.start == two.start);
  CHECK(one.end == two.end);
  CHECK(one.policy_succeeded == two.policy_succeeded);
  // The stall guard counts integrator steps because they repeat exactly, unlike wall time.
  CHECK(one.integrator_attempts > 0);
  CHECK(one.integrator_attempts == two.integrator_attempts);
  CHECK(one.peak_integrator_rate == two.peak_integrator_rate);
}

using ground::testing::exampleText;

TEST_CASE("a start with the bin in both hands is set up as lifted together, and placing works") {
  Sim sim(exampleText("storage.btg"));
  TrialRequest r;
  r.policy = *sim.domain->findPolicy("dual_place");
  r.objects = {sim.object("left_franka"), sim.object("right_franka"),
               sim.object("center_big_box"), sim.object("box_board")};
  r.start = {sim.literal("Holding", {"left_franka", "center_big_box"}),
             sim.literal("Holding", {"right_franka", "center_big_box"}),
             sim.literal("InReach", {"left_franka", "box_board"}),
             sim.literal("InReach", {"right_franka", "box_board"})};
  r.randomize_others = true;
  r.seed = 5;
  TrialResult t = sim.runner->run(r);
  for (const std::string& p : t.problems) INFO(p);
  INFO(t.failure_reason);
  REQUIRE(t.realized);
  CHECK(t.start.holds(sim.atom("Holding", {"left_franka", "center_big_box"})));
  CHECK(t.start.holds(sim.atom("Holding", {"right_franka", "center_big_box"})));
  CHECK_FALSE(t.start.holds(sim.atom("On", {"center_big_box", "center_table"})));
  CHECK(t.policy_succeeded);
  CHECK(t.end.holds(sim.atom("On", {"center_big_box", "box_board"})));
  CHECK(t.end.holds(sim.atom("HandEmpty", {"left_franka"})));
  CHECK(t.end.holds(sim.atom("HandEmpty", {"right_franka"})));
}

TEST_CASE("a closed start whose reach of a cup no set-up reproduces still sets up its arrangement") {
  // A trial's end in Pour: the left cup on the right table, and the left arm reaching it (it had
  // carried it there). No set-up puts the cup there within the left arm's reach, and the reach
  // of a movable object is left to the physics: what rests where is set up, the sensed start
  // says the rest.
  Sim sim(exampleText("pour.btg"));
  TrialRequest r;
  r.start = {sim.literal("On", {"left_cup", "right_table"}),
             sim.literal("On", {"right_cup", "right_table"}),
             sim.literal("On", {"left_milk", "left_table"}),
             sim.literal("On", {"right_milk", "right_table"}),
             sim.literal("HandEmpty", {"left_franka"}),
             sim.literal("HandEmpty", {"right_franka"}),
             sim.literal("InReach", {"left_franka", "left_table"}),
             sim.literal("InReach", {"right_franka", "right_table"}),
             sim.literal("InReach", {"left_franka", "left_cup"})};
  r.randomize_others = false;
  r.closed = {*sim.domain->findPredicate("On"), *sim.domain->findPredicate("InReach")};
  r.seed = 3;
  TrialResult t = sim.runner->run(r);
  for (const std::string& p : t.problems) INFO(p);
  REQUIRE(t.realized);
  CHECK(t.start.holds(sim.atom("On", {"left_cup", "right_table"})));
  CHECK(t.start.holds(sim.atom("InReach", {"left_franka", "left_table"})));
  CHECK_FALSE(t.start.holds(sim.atom("InReach", {"left_franka", "left_cup"})));
}

void groundInSimulation(const std::string& text) {
  Sim sim(text);
  ground::GroundOptions options;
  options.jobs = 2;
  ground::GroundResult result = ground::Ground(*sim.domain, *sim.runner, options);
  INFO(ground::reportText(result, options));
  CHECK(result.complete);
  CHECK(result.consistent);
}

TEST_CASE("Blocks grounds from holes in the simulation") {
  groundInSimulation(ground::testing::blocksWith(kHoles));
}

TEST_CASE("Cover grounds from holes in the simulation") {
  groundInSimulation(ground::testing::coverWith(R"(
action Pick(r: arm, x: block, s: surface) { pre: ?; add: ?; del: ?; policy: top_grasp; }
action PutAt(r: arm, x: block, s: place) { pre: ?; add: ?; del: ?; policy: place_on; }
)"));
}

}  // namespace

TEST_CASE("a door opened from a set-up start, and one asked to open beyond the arm's reach") {
  // Tidy Home: the Fetch set up in front of the cabinet (its arm stretched out at zero), the door
  // shut. The door reads open from 85°. A 90° swing opens it: the reach to the handle takes the
  // posture from which its arc can be followed, not the wrist-flipped one the IK's descent from
  // the singular start gave, from which the arc ran into the shoulder pan's limit at 75°.
  // Asked for 150° or 165°, the arm follows the handle to about 135° and stops; the larger angle
  // leaves more of the policy undone, which tells the hyperparameter search which way to go.
  Sim sim(exampleText("tidy_home.btg"));
  auto open = [&](double degrees) {
    TrialRequest r;
    r.policy = *sim.domain->findPolicy("open_door");
    r.objects = {sim.object("fetch"), sim.object("cabinet")};
    r.hyperparameters = {degrees * M_PI / 180, 0.08};
    r.start = {sim.literal("On", {"book", "table"}), sim.literal("On", {"banana", "table"}),
               sim.literal("On", {"pen", "breakfast_table"}), sim.literal("HandEmpty", {"fetch"}),
               sim.literal("InReach", {"fetch", "cabinet"}), sim.literal("IsClosed", {"cabinet"}),
               sim.literal("IsClosed", {"fridge"})};
    r.randomize_others = false;
    r.closed = {*sim.domain->findPredicate("On"), *sim.domain->findPredicate("InReach")};
    r.seed = 1;
    TrialResult t = sim.runner->run(r);
    INFO(t.failure_reason);
    REQUIRE(t.realized);
    return t;
  };
  auto unfinished = [](const TrialResult& t) {
    for (const auto& [name, value] : t.errors)
      if (name == "unfinished_fraction") return value;
    return -1.0;
  };
  const TrialResult right = open(90);
  INFO(right.failure_reason);
  CHECK(right.policy_succeeded);
  CHECK(right.end.holds(sim.atom("IsOpen", {"cabinet"})));
  CHECK(unfinished(right) == -1.0);  // reported only for a failure
  const TrialResult far = open(150), farther = open(165);
  REQUIRE_FALSE(far.policy_succeeded);
  REQUIRE_FALSE(farther.policy_succeeded);
  CHECK(far.failure_reason.find("swing") != std::string::npos);
  CHECK(unfinished(far) > 0);
  CHECK(unfinished(far) < unfinished(farther));
  CHECK(unfinished(farther) < 1);
}

}  // namespace btgc::trial

namespace btgc::trial {
namespace {

// Tidy Home from absent models, seed 1 (session 16): a probe of TopGrasp without Clear(x) closed
// the gripper on the 1.5 cm pen with the 18 cm banana lying across it, and the integrator crawled:
// 739 s of wall time for 7.5 s of world time. The same start and seed now stall within a tenth
// of a second of world time after the gripper starts to close, and the trial ends there (no
// settling afterwards, which would crawl on).
TEST_CASE("a grasp that presses the pen under the banana into the table fails as stalled") {
  Sim sim(exampleText("tidy_home_bare.btg"));
  TrialRequest r;
  r.policy = *sim.domain->findPolicy("top_grasp");
  r.objects = {sim.object("fetch"), sim.object("pen")};
  r.hyperparameters = {0.14727238727924485, 0.0};  // approach, yaw: the probe's draw
  r.start = {sim.literal("On", {"book", "table"}),  sim.literal("On", {"banana", "pen"}),
             sim.literal("On", {"pen", "table"}),   sim.literal("HandEmpty", {"fetch"}),
             sim.literal("InReach", {"fetch", "table"})};
  r.randomize_others = false;
  for (const char* name : {"On", "Holding", "HandEmpty"})
    r.closed.push_back(*sim.domain->findPredicate(name));
  r.seed = 4989533790749604642ull;
  TrialResult t = sim.runner->run(r);
  INFO(t.failure_reason);
  REQUIRE(t.realized);
  CHECK(t.start.holds(sim.atom("On", {"banana", "pen"})));
  CHECK_FALSE(t.policy_succeeded);
  CHECK(t.failure_reason.find("close(fetch): the simulation stalled") != std::string::npos);
  CHECK(t.peak_integrator_rate > arm::ArmOptions{}.max_integrator_rate);
  CHECK(t.simulated_seconds < 7.5);
}

}  // namespace
}  // namespace btgc::trial
