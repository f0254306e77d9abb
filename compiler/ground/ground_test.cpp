// Ground() end to end against the symbolic tabletop: holes, defects and bare domains.
#include "compiler/ground/ground.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "compiler/ground/grounding_context.h"
#include "compiler/ground/schema.h"
#include "compiler/ground/testing/ground_test_util.h"
#include "compiler/ground/testing/tabletop_world.h"
#include "compiler/ground/trial_pool.h"

namespace btgc::ground {
namespace {

using testing::blocksWith;
using testing::checkText;
using testing::coverWith;
using testing::exampleText;
using testing::FakeTrialRunner;
using testing::TabletopWorld;

const GroundedAction& action(const GroundResult& r, const model::Domain& d, const std::string& name) {
  for (const GroundedAction& a : r.actions)
    if (a.schema.name(d) == name) return a;
  FAIL("no action " << name);
  return r.actions.front();
}

std::string text(const GroundResult& r, const GroundedAction& a) {
  return modelText(*r.domain, a.schema.decl, a.model);
}

GroundResult groundFake(const model::Domain& d, GroundOptions options = {},
                        testing::TabletopRules rules = {}) {
  TabletopWorld world(d, rules);
  FakeTrialRunner runner(world);
  return Ground(d, runner, options);
}

const char* kBlocksHoles = R"(
action Pick(r: arm, x: block, s: surface) { pre: ?; add: ?; del: ?; policy: top_grasp; }
action Stack(r: arm, x: block, s: block) { pre: ?; add: ?; del: ?; policy: place_on; }
)";

TEST_CASE("Blocks with every clause a hole grounds to a complete system") {
  auto d = checkText(blocksWith(kBlocksHoles));
  GroundResult r = groundFake(*d);
  for (const TaskOutcome& t : r.tasks) INFO(t.name << ": " << t.missing);
  CHECK(r.complete);
  CHECK(r.consistent);
  CHECK(r.asr() == 1.0);
  const GroundedAction& pick = action(r, *d, "Pick");
  const GroundedAction& stack = action(r, *d, "Stack");
  CHECK(pick.status == ActionStatus::Verified);
  CHECK(stack.status == ActionStatus::Verified);
  INFO(text(r, pick));
  INFO(text(r, stack));
  CHECK(contains(pick.model.add, pick.model.add.front()));
  // What the physics says: grasping needs a clear block and an empty hand; stacking needs the
  // block held and the target clear.
  CHECK(text(r, pick).find("Clear(x)") != std::string::npos);
  CHECK(text(r, pick).find("HandEmpty(r)") != std::string::npos);
  CHECK(text(r, stack).find("On(x, s)") != std::string::npos);
  CHECK(text(r, pick).find("On(x, s)") != std::string::npos);
  CHECK(text(r, pick).find("_") == std::string::npos);
  CHECK(text(r, stack).find("Clear(s)") != std::string::npos);
  CHECK(r.candidates_proposed >= 2);
  CHECK(r.candidates_verified >= 2);
}

TEST_CASE("grounding is reproducible from the seed and independent of --jobs") {
  auto d = checkText(blocksWith(kBlocksHoles));
  GroundOptions one;
  one.seed = 7;
  GroundOptions two = one;
  two.jobs = 2;
  GroundResult a = groundFake(*d, one), b = groundFake(*d, two);
  REQUIRE(a.actions.size() == b.actions.size());
  for (std::size_t i = 0; i < a.actions.size(); ++i) {
    CHECK(text(a, a.actions[i]) == text(b, b.actions[i]));
    CHECK(a.actions[i].stats.trials == b.actions[i].stats.trials);
  }
  CHECK(a.trials == b.trials);
}

TEST_CASE("Cover with holes grounds") {
  auto d = checkText(coverWith(R"(
action Pick(r: arm, x: block, s: surface) { pre: ?; add: ?; del: ?; policy: top_grasp; }
action PutAt(r: arm, x: block, s: place) { pre: ?; add: ?; del: ?; policy: place_on; }
)"));
  GroundResult r = groundFake(*d);
  for (const TaskOutcome& t : r.tasks) INFO(t.name << ": " << t.missing);
  CHECK(r.complete);
}

TEST_CASE("a missing precondition is repaired from execution evidence") {
  auto d = checkText(blocksWith(R"(
action Pick(r: arm, x: block, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Stack(r: arm, x: block, s: block) {
  pre: Holding(r, x);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x), Clear(s);
  policy: place_on;
}
)"));
  GroundResult r = groundFake(*d);
  CHECK(r.complete);
  const GroundedAction& stack = action(r, *d, "Stack");
  CHECK(stack.status == ActionStatus::Verified);
  CHECK(text(r, stack).find("Clear(s)") != std::string::npos);
  bool reported = false;
  for (const Refinement& ref : r.refinements) {
    INFO(ref.action << " " << ref.kind << " " << ref.change << ": " << ref.evidence);
    reported = reported || (ref.action == "Stack" && ref.kind == "added precondition" &&
                            ref.change == "Clear(s)");
  }
  CHECK(reported);
}

TEST_CASE("a domain without action models grounds from its policy templates") {
  auto d = checkText(blocksWith(""));
  GroundResult r = groundFake(*d);
  for (const TaskOutcome& t : r.tasks) INFO(t.name << ": " << t.missing);
  for (const GroundedAction& a : r.actions) INFO(a.schema.name(*r.domain) << ": " << text(r, a) << " " << a.note);
  CHECK(r.complete);
}

// Without action models, a schema is named after its policy template in CamelCase; all
// top-level names share one namespace, so a task set called Handover makes `handover`'s schema
// HandoverAction (else the grounded .btg would declare Handover twice and fail to check).
TEST_CASE("a derived schema's name avoids every top-level name") {
  std::shared_ptr<const model::Domain> checked = checkText(R"(
domain handover;
import "std/manipulation.btg";
policy handover(from: arm, to: arm, x: movable) { open(to); close(to); open(from); }
tasks Handover {
  objects left, right: arm;
  objects box: block;
  objects table: place;
  init: HandEmpty(right), Holding(left, box);
  task give: goal Holding(right, box);
}
)");
  model::Domain domain = *checked;
  std::vector<std::string> names;
  for (const Schema& s : schemasOf(domain)) names.push_back(s.name(domain));
  CHECK(std::find(names.begin(), names.end(), "HandoverAction") != names.end());
  CHECK(std::find(names.begin(), names.end(), "Handover") == names.end());
}

// Init states InReach of the table only; the written Pick speaks of reach of the block. The
// world's reading of that kind of atom completes the init, as it does for predicates the author
// never mentions; else the plans would take every block to be out of reach.
TEST_CASE("init is completed from sensing for a mentioned predicate's atoms of a kind it never states") {
  std::string text = blocksWith(R"(
action Pick(r: arm, x: block, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x), InReach(r, x);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Stack(r: arm, x: block, s: block) {
  pre: Holding(r, x), Clear(s);
  add: On(x, s), HandEmpty(r), Clear(x);
  del: Holding(r, x), Clear(s);
  policy: place_on;
}
)");
  const std::string init = "init: HandEmpty(panda),";
  text.replace(text.find(init), init.size(), "init: HandEmpty(panda), InReach(panda, table),");
  auto d = checkText(text);
  GroundResult r = groundFake(*d);
  for (const TaskOutcome& t : r.tasks) INFO(t.name << ": " << t.missing);
  CHECK(r.complete);
  REQUIRE(r.init_completions.size() == 1);
  std::vector<std::string> completed;
  for (const model::GroundLiteral& l : r.init_completions[0])
    completed.push_back(r.domain->toString(l, r.domain->task_sets[0]));
  CHECK(std::find(completed.begin(), completed.end(), "InReach(panda, a)") != completed.end());
}

TEST_CASE("a written wildcard is of the kind the action's other literal of its predicate names") {
  // tidy_home_defects.btg: MoveTo(r, s: fixture) adds InReach(r, s) and deletes InReach(r, _),
  // the fixture the base leaves. The reach of the object in the hand travels with the base; it
  // is no kind the author wrote, so it is no evidence against the delete.
  auto d = checkText(exampleText("tidy_home_defects.btg"));
  TabletopWorld world(*d);
  FakeTrialRunner runner(world);
  GroundOptions options;
  GroundingContext ctx(*d, runner, options, nullptr);
  const model::TaskSet& set = ctx.domain.task_sets.at(0);
  auto atom = [&](const std::string& a, const std::string& b) {
    Atom out;
    out.predicate = *ctx.domain.findPredicate("InReach");
    for (const std::string& name : {a, b})
      for (model::ObjectIndex o = 0; o < set.objects.size(); ++o)
        if (ctx.domain.nameOf(set.objects[o].name) == name) out.args.push_back(o);
    REQUIRE(out.args.size() == 2);
    return out;
  };
  CHECK(ctx.relevant(0, atom("fetch", "cabinet")));
  CHECK(ctx.relevant(0, atom("fetch", "breakfast_table")));
  CHECK_FALSE(ctx.relevant(0, atom("fetch", "book")));
}

TEST_CASE("Cook Meal without action models grounds from its policy templates") {
  // The largest task set from nothing but predicates, templates and tasks: putting food in an
  // oven is put_inside where the container is an appliance and its door open (onto anything
  // else it sets the food on top), the base carries what the hand holds, and the switch is
  // learned both ways. Before the experiments took turns among the schemas, replicated a
  // first success and the what-if questions skipped relaxations already tried, 0 of 30 seeds
  // grounded.
  auto d = checkText(exampleText("cook_meal_bare.btg"));
  for (std::uint64_t seed : {1, 2}) {  // 5-10 s each, most of it planning
    CAPTURE(seed);
    GroundOptions options;
    options.seed = seed;
    GroundResult r = groundFake(*d, options);
    CHECK(r.complete);
    CHECK(r.consistent);
    if (!r.complete) continue;
    const std::string oven = text(r, action(r, *r.domain, "PutInside_appliance"));
    CHECK(oven.find("IsOpen(c)") != std::string::npos);
    CHECK(oven.find("In(x, c)") != std::string::npos);
  }
}

TEST_CASE("a goal that the way to another goal undoes is sought from the policy that restores it") {
  // Tidy Home's hard task: the banana into the fridge, and the fridge closed. Opening the door
  // deletes IsClosed(fridge), so with a Close that adds nothing the two goals never hold
  // together and no literal is missing an achiever: the pair itself says which is. (In
  // Simbody, a close learned from doors already shut added nothing.)
  std::string source = exampleText("tidy_home.btg");
  const std::string written = "  add: IsClosed(c);\n";
  const std::size_t at = source.find(written);
  REQUIRE(at != std::string::npos);
  source.replace(at, written.size(), "  add: HandEmpty(r);\n");
  auto d = checkText(source);
  for (std::uint64_t seed : {1, 2}) {
    CAPTURE(seed);
    GroundOptions options;
    options.seed = seed;
    GroundResult r = groundFake(*d, options);
    CHECK(r.complete);
    CHECK(text(r, action(r, *r.domain, "Close")).find("add: IsClosed(c)") != std::string::npos);
  }
}

TEST_CASE("Storage, Tidy Home, Pour, Handover and Cook Meal ground where one rule each decides") {
  // Seeds whose grounding turned on one rule (under a second each), from absent models or holes:
  struct Case {
    const char* file;
    std::uint64_t seed;
    const char* rule;
  };
  const Case cases[] = {
      // the bin's PutInside copy does not inherit a second arm from two-arm starts:
      // Holding(_, x) beside Holding(r, x) is a stale delete, not a parameter
      {"storage_bare.btg", 1, "a widened delete stays a delete"},
      // DualLift never ran through from created situations; the tasks' states have both
      // hands empty beside the bin
      {"storage_bare.btg", 6, "never-ran probes alternate created and reachable starts"},
      // On(c, _) names the bin's support in 7 of 11 consistent trials (the bin on a lego in
      // the others): PutInside_bin gains s with On(c, s), InReach(r, s)
      {"storage_bare.btg", 13, "an extension's pattern names an object in most trials"},
      // grasping without reach "plans" every task and is needed; the next answer, carrying
      // with a full hand, is not
      {"tidy_home_bare.btg", 3, "the what-if tries its next answers when the round is empty"},
      {"tidy_home_bare.btg", 14, "the what-if tries its next answers when the round is empty"},
      // the pour from a full jug, proposed because planning needs a half-full cup, is not
      // replaced before verification by the pour from a half-full one (induced from trials
      // without IsFull(src)), from which no task can start; that one becomes a variant
      {"pour_bare.btg", 4, "a candidate gives way only to a model that plans as much"},
      // Place learned without On(x, s) (the trials that put x on what stood on s); asked for
      // On(x, s), it induced the model rejected before for its stale Clear(s), and the request
      // stuck: it is asked again, and the later model carries the stale delete
      {"handover_holes.btg", 5, "stale deletes carry over; a rejected model leaves no request"},
      {"handover_holes.btg", 19, "stale deletes carry over; a rejected model leaves no request"},
      // Place, asked to do without Holding(r, x), was consistent from empty hands next to an
      // object already on s, and then required On(x, s), which it adds: neither a trial where
      // no effect happened nor a precondition that is the model's own effect counts (either
      // rule alone decides this seed)
      {"pour_holes.btg", 7, "a trial that changed nothing is no evidence; no pre asks for an add"},
      // Place rejected for the Clear(fridge) it deletes (2 of 2 trials, two settings): the
      // refiner counted only the incumbent setting's trials (1) and found nothing to change
      {"tidy_home_holes.btg", 22, "a stale belief is counted over every setting of the policy"},
      // the put into an open oven, asked for In(x, c), gave way before verification to the put
      // onto a closed one, which plans no more tasks and adds no In
      {"cook_meal_holes.btg", 6, "a candidate gives way only to a model that adds what it was asked"},
      // the written Place gained Clear(s) from a cup with a carton on it, after the model
      // without it was rejected; the hard task puts the carton back on its table beside the
      // cup: that refinement is relaxed, and a copy for places goes without it
      {"pour_defects.btg", 1, "a precondition refinement added to a written model can be relaxed"},
      // the written Place, without Clear(s), fails onto a carton with a cup on it and works onto
      // tables, which are never clear: Clear(s) separates the vessels' failures only
      {"pour.btg", 9, "a literal that separates the failures of one type is added"},
      // PutIn without IsOpen(c): one trial was consistent with the incumbent setting, four with
      // others, all into open containers; the five failures were all into closed ones
      {"tidy_home_defects.btg", 28, "with one incumbent success, every setting's successes count"},
  };
  for (const Case& c : cases) {
    const std::string file = c.file, rule = c.rule;
    CAPTURE(file);
    CAPTURE(c.seed);
    CAPTURE(rule);
    auto d = checkText(exampleText(c.file));
    GroundOptions options;
    options.seed = c.seed;
    GroundResult r = groundFake(*d, options);
    CHECK(r.complete);
    CHECK(r.consistent);
  }
}

TEST_CASE("a precondition dropped where the policy made other beliefs false deletes them") {
  // A grasp with a full hand opens it first and drops what it held, as in the Simbody world. A
  // Pick that grounding relaxes to do without HandEmpty(r) must then delete Holding(r, _), or
  // plans would have the hand hold two objects. Seeds where Pick ends without HandEmpty(r); on
  // Cook Meal seed 12 only the relaxation's own evidence gives the delete (the refiner's on the
  // others).
  testing::TabletopRules rules;
  rules.grasp_opens_first = true;
  const std::pair<const char*, std::uint64_t> cases[] = {
      {"cook_meal_holes.btg", 12}, {"cook_meal_holes.btg", 1}, {"handover_holes.btg", 15},
      {"tidy_home_holes.btg", 24}, {"pour_holes.btg", 29}};
  std::size_t relaxed = 0;
  for (const auto& [file, seed] : cases) {
    const std::string name = file;
    CAPTURE(name);
    CAPTURE(seed);
    auto d = checkText(exampleText(file));
    GroundOptions options;
    options.seed = seed;
    GroundResult r = groundFake(*d, options, rules);
    for (const GroundedAction& a : r.actions) {
      if (a.status != ActionStatus::Verified || a.schema.name(*r.domain).rfind("Pick", 0) != 0) continue;
      const std::string model = text(r, a);
      if (model.find("HandEmpty(r)") < model.find("add:")) continue;
      ++relaxed;
      INFO(model);
      CHECK(model.find("Holding(r, _)", model.find("del:")) != std::string::npos);
    }
  }
  CHECK(relaxed > 0);  // the seeds still exercise the rule
}

TEST_CASE("no grounded action needs a precondition its policy breaks before its effects hold") {
  // Watched trials with doors that swing through ajar: an Open that required IsClosed(c) would
  // be halted by the reactive tree as soon as the door moved (it was verified, and every plan
  // through it failed at run time in Simbody).
  testing::TabletopRules rules;
  rules.doors_swing = true;
  for (const char* file : {"tidy_home_holes.btg", "cook_meal_holes.btg"}) {
    auto d = checkText(exampleText(file));
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const std::string name = file;
      CAPTURE(name);
      CAPTURE(seed);
      GroundOptions options;
      options.seed = seed;
      GroundResult r = groundFake(*d, options, rules);
      CHECK(r.complete);
      for (const GroundedAction& a : r.actions) {
        if (a.status != ActionStatus::Verified) continue;
        const std::string model = text(r, a);
        const std::string pre = model.substr(0, model.find("add:"));
        INFO(a.schema.name(*r.domain) << ": " << model);
        const std::string head = a.schema.name(*r.domain);
        if (head.rfind("Open", 0) == 0) CHECK(pre.find(" IsClosed(") == std::string::npos);
        if (head.rfind("Close", 0) == 0) CHECK(pre.find(" IsOpen(") == std::string::npos);
      }
    }
  }
}

// A runner as slow as the physics: each trial takes `seconds` of wall time.
class SlowRunner : public TrialRunner {
 public:
  SlowRunner(TrialRunner& inner, double seconds) : inner_(inner), seconds_(seconds) {}
  TrialResult run(const TrialRequest& request) override {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds_));
    return inner_.run(request);
  }
  bool senses(model::PredicateId p) const override { return inner_.senses(p); }
  std::string name() const override { return "slow"; }

 private:
  TrialRunner& inner_;
  double seconds_;
};

TEST_CASE("the wall-time budget stops the trials of a round, not only the rounds") {
  // Before, the budget was read between rounds only: a round of relaxations in Simbody ran
  // 9 minutes past it. At 50 ms a trial, a 0.12 s budget ends inside the first round of 8
  // probes; the trials left of it are skipped, and their starts are not taken for unrealizable.
  auto d = checkText(exampleText("blocks_holes.btg"));
  TabletopWorld world(*d);
  FakeTrialRunner fake(world);
  SlowRunner slow(fake, 0.05);
  GroundOptions options;
  options.seed = 1;
  options.budget_seconds = 0.12;
  GroundResult r = Ground(*d, slow, options);
  CHECK(r.interrupted);
  CHECK(r.stopped_by == "budget");
  std::size_t ran = 0, skipped = 0;
  for (const TrialRecord& t : r.trial_log) {
    const std::vector<std::string>& p = t.result.problems;
    if (std::find(p.begin(), p.end(), std::string(kInterrupted)) != p.end()) ++skipped;
    else ++ran;
  }
  CHECK(ran < 8);
  CHECK(skipped > 0);
}

TEST_CASE("every example variant grounds to a result, whatever the seed (no crash, no hang)") {
  // Every holes, bare and defects variant of the seven task sets, in the symbolic world: the
  // engine must always end with a report, complete or not (a proposer once kept a reference
  // into the schema list across adding a narrowed schema, and crashed on Storage from bare).
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(BTGC_SOURCE_ROOT) + "/examples")) {
    const std::string name = entry.path().filename().string();
    if (name.find("_bare.btg") != std::string::npos || name.find("_holes.btg") != std::string::npos ||
        name.find("_defects.btg") != std::string::npos)
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 14);
  for (const std::string& file : files) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    auto d = checkText(text.str());
    for (std::uint64_t seed : {1, 2}) {
      CAPTURE(file);
      CAPTURE(seed);
      GroundOptions options;
      options.seed = seed;
      GroundResult r = groundFake(*d, options);
      std::size_t tasks = 0;
      for (const model::TaskSet& set : d->task_sets) tasks += set.tasks.size();
      CHECK(r.tasks.size() == tasks);
      if (file.find("/blocks_") != std::string::npos || file.find("/cover_") != std::string::npos)
        CHECK(r.complete);
    }
  }
}

}  // namespace
}  // namespace btgc::ground
