// The refiner repairs each of the paper's Table-3 defects from execution evidence alone (through
// Ground(), against the symbolic tabletop, whose hidden physics has the failure each defect
// relies on).
#include "compiler/ground/refiner.h"
#include "compiler/ground/completeness.h"
#include "compiler/ground/contrast.h"
#include "compiler/ground/proposer.h"
#include "compiler/ground/evidence_model.h"
#include "compiler/ground/report.h"

#include <doctest/doctest.h>

#include "compiler/ground/testing/ground_test_util.h"
#include "compiler/ground/testing/tabletop_world.h"

namespace btgc::ground {
namespace {

using testing::checkText;
using testing::FakeTrialRunner;
using testing::TabletopRules;
using testing::TabletopWorld;

struct Grounded {
  std::shared_ptr<const model::Domain> domain;
  GroundResult result;

  const GroundedAction& action(const std::string& name) const {
    // A derived schema's name (PutInside_appliance) is a symbol of the grounded domain only.
    const model::Domain& names = result.domain ? *result.domain : *domain;
    for (const GroundedAction& a : result.actions)
      if (a.schema.name(names) == name) return a;
    FAIL("no action " << name);
    return result.actions.front();
  }
  std::string model(const std::string& name) const {
    const GroundedAction& a = action(name);
    return modelText(*result.domain, a.schema.decl, a.model);
  }
  bool refined(const std::string& action, const std::string& kind, const std::string& change) const {
    for (const Refinement& r : result.refinements)
      if (r.action == action && r.kind == kind && r.change == change) return true;
    return false;
  }
  std::string refinements() const { return reportText(result, {}, {false}); }
};

Grounded ground(const std::string& text, TabletopRules rules = {}, std::uint64_t seed = 1) {
  Grounded g{checkText(text), {}};
  TabletopWorld world(*g.domain, rules);
  FakeTrialRunner runner(world);
  GroundOptions options;
  options.seed = seed;
  g.result = Ground(*g.domain, runner, options);
  return g;
}

// A grounding context over the symbolic tabletop for running chosen trials by hand, with the
// objects and ground atoms of the domain's first task set by name.
struct HandRun {
  explicit HandRun(const model::Domain& domain, TabletopRules rules = {})
      : world(domain, std::move(rules)), runner(world), ctx(domain, runner, options, nullptr) {}
  model::ObjectIndex object(const std::string& name) const {
    const model::TaskSet& set = ctx.domain.task_sets.front();
    for (model::ObjectIndex o = 0; o < set.objects.size(); ++o)
      if (ctx.domain.nameOf(set.objects[o].name) == name) return o;
    FAIL("no object " << name);
    return model::ObjectIndex{0};
  }
  std::uint32_t schema(const std::string& name) const {
    for (std::uint32_t i = 0; i < ctx.schemas.size(); ++i)
      if (ctx.schemas[i].schema.name(ctx.domain) == name) return i;
    FAIL("no schema " << name);
    return 0;
  }
  // A trial of the schema's first template from exactly `start` (nothing else randomised).
  TrialPlan trial(std::uint32_t schema, std::vector<model::ObjectIndex> binding,
                  std::vector<model::GroundLiteral> start) const {
    TrialPlan p;
    p.schema = schema;
    p.binding = std::move(binding);
    p.policy = ctx.schemas[schema].schema.decl.policies.front();
    p.start = std::move(start);
    p.randomize_others = false;
    p.purpose = "test";
    return p;
  }
  model::GroundLiteral atom(const std::string& predicate, std::vector<model::ObjectIndex> args) const {
    model::GroundLiteral l;
    l.predicate = *ctx.domain.findPredicate(predicate);
    l.args = std::move(args);
    return l;
  }
  TabletopWorld world;
  FakeTrialRunner runner;
  GroundOptions options;
  GroundingContext ctx;
};

const char* kContainers = R"(
domain storage;
import "std/manipulation.btg";
type container : surface keypoints(handle);
type item : movable;
sense test_inside(x: movable, c: container);
sense test_open(c: container);
predicate In(x: movable, c: container) sense test_inside(x, c);
predicate IsOpen(c: container) sense test_open(c);

policy put_in(r: arm, x: movable, c: container) {
  reach(r, above(c.top, 10cm), 0deg);
  open(r);
  retreat(r, 10cm);
}
policy open_container(r: arm, c: container) {
  reach(r, c.handle, 0deg);
  close(r);
  retreat(r, 10cm);
  open(r);
}

scene room {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  fixture cabinet: container = box(30cm, 30cm, 30cm) at (0.5, 0.4, 0.15);
  object apple: item = box(4cm, 4cm, 4cm) at (0.45, -0.15, 0.02) mass 0.1kg;
}

tasks Storage in room {
  init: HandEmpty(panda), On(apple, table), Clear(apple);
  task store: goal In(apple, cabinet);
}

action Pick(r: arm, x: item, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Open(r: arm, c: container) {
  pre: HandEmpty(r);
  add: IsOpen(c);
  policy: open_container;
}
)";

TEST_CASE("PutIn missing IsOpen(container): the precondition is added") {
  Grounded g = ground(std::string(kContainers) + R"(
action PutIn(r: arm, x: item, c: container) {
  pre: Holding(r, x);
  add: In(x, c), HandEmpty(r);
  del: Holding(r, x);
  policy: put_in;
}
)");
  INFO(g.refinements());
  CHECK(g.result.complete);
  CHECK(g.action("PutIn").status == ActionStatus::Verified);
  CHECK(g.model("PutIn").find("IsOpen(c)") != std::string::npos);
  CHECK(g.refined("PutIn", "added precondition", "IsOpen(c)"));
}

TEST_CASE("Stack missing Clear(y): the precondition is added") {
  Grounded g = ground(testing::blocksWith(R"(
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
  INFO(g.refinements());
  CHECK(g.result.complete);
  CHECK(g.refined("Stack", "added precondition", "Clear(s)"));
}

TEST_CASE("dual-arm Lift missing the second Holding: the precondition is added") {
  Grounded g = ground(R"(
domain dual;
import "std/manipulation.btg";
type box_item : movable;
policy carry_together(r1: arm, r2: arm, x: movable, s: surface) {
  lift(r1, 10cm);
  lift(r2, 10cm);
  open(r1);
  open(r2);
}
policy grasp_left(r1: arm, x: movable) { open(r1); reach(r1, x.grasp, 0deg); close(r1); }
policy grasp_right(r2: arm, x: movable) { open(r2); reach(r2, x.grasp, 0deg); close(r2); }
scene bench {
  robot left: arm = urdf("robots/panda.urdf") at (0, 0.4, 0);
  robot right: arm = urdf("robots/panda.urdf") at (0, -0.4, 0);
  fixture table: place = box(1.0m, 1.6m, 4cm) at (0.5, 0, -0.02);
  fixture shelf: place = box(40cm, 40cm, 4cm) at (0.6, 0, 0.3);
  object big: box_item = box(30cm, 20cm, 20cm) at (0.5, 0, 0.1) mass 8kg;
}
tasks DualLift in bench {
  init: HandEmpty(left), HandEmpty(right), On(big, table), Clear(big);
  task up: goal On(big, shelf);
}
action GraspLeft(r1: arm, x: box_item, s: surface) {
  pre: HandEmpty(r1), On(x, s), Clear(x);
  add: Holding(r1, x);
  del: HandEmpty(r1), On(x, s);
  policy: grasp_left;
}
action GraspRight(r2: arm, x: box_item) {
  pre: HandEmpty(r2), Clear(x);
  add: Holding(r2, x);
  del: HandEmpty(r2);
  policy: grasp_right;
}
action Lift(r1: arm, r2: arm, x: box_item, s: surface) {
  pre: Holding(r1, x);
  add: On(x, s), HandEmpty(r1), HandEmpty(r2);
  del: Holding(r1, x), Holding(r2, x);
  policy: carry_together;
}
)",
                      [] {
                        TabletopRules rules;
                        rules.heavy = {"big"};
                        return rules;
                      }());
  INFO(g.refinements());
  CHECK(g.refined("Lift", "added precondition", "Holding(r2, x)"));
  CHECK(g.model("Lift").find("Holding(r2, x)") != std::string::npos);
}

// Random starts where a two-arm Lift's written pre holds seldom have the second arm on the box
// too, so its verification may end with one consistent trial or none: too few for a contrast.
// The model's own del names what it expects to hold; the failures show it never did.
TEST_CASE("two-arm Lift that succeeded once or never: the Holding it deletes becomes a precondition") {
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain storage;
import "std/household.btg";
import "std/dual_arm.btg";
action Lift(a: arm, b: arm, x: bin, s: surface) {
  pre: Holding(a, x), InReach(a, s), InReach(b, s);
  add: On(x, s), HandEmpty(a), HandEmpty(b);
  del: Holding(a, x), Holding(b, x);
  policy: dual_place;
}
tasks Storage {
  objects left, right: arm;
  objects box: bin;
  objects table, board: place;
  init: HandEmpty(left), HandEmpty(right), On(box, table), InReach(left, table),
        InReach(left, board), InReach(right, table), InReach(right, board);
  task hard: goal On(box, board);
}
)");
  HandRun run(*domain);  // a bin is heavy: one arm cannot carry it
  GroundingContext& ctx = run.ctx;
  const std::uint32_t lift = 0;
  const model::ActionSchema& decl = ctx.schemas[lift].schema.decl;
  auto object = [&](const std::string& name) { return run.object(name); };
  auto atom = [&](const std::string& p, std::vector<model::ObjectIndex> args) {
    return run.atom(p, std::move(args));
  };
  const model::ObjectIndex left = object("left"), right = object("right"), box = object("box"),
                           board = object("board");
  const model::PolicyId policy = decl.policies.front();
  const std::vector<double> defaults = ctx.sampler.incumbent(lift, policy);
  auto liftFrom = [&](bool both_hold) {
    TrialPlan p;
    p.schema = lift;
    p.binding = {left, right, box, board};
    p.policy = policy;
    p.hyperparameters = defaults;
    p.start = {atom("Holding", {left, box}), atom("InReach", {left, board}),
               atom("InReach", {right, board}),
               both_hold ? atom("Holding", {right, box}) : atom("HandEmpty", {right})};
    p.purpose = "test";
    return p;
  };
  std::vector<TrialPlan> plans(5, liftFrom(false));
  VerificationOutcome outcome;
  outcome.policy = policy;
  SUBCASE("one consistent trial") {
    plans.push_back(liftFrom(true));
    outcome.hyperparameters = defaults;
  }
  SUBCASE("no consistent trial") {}
  ctx.run(plans);
  const ActionModel written = ctx.schemas[lift].schema.given();
  RefinementProposal r = refine(ctx, lift, written, outcome);
  INFO(r.why);
  REQUIRE(r.model);
  CHECK(modelText(ctx.domain, decl, *r.model).find("pre: Holding(a, x), Holding(b, x)") !=
        std::string::npos);
  bool added = false;
  for (const Refinement& c : r.changes)
    added = added || (c.kind == "added precondition" && c.change == "Holding(b, x)");
  CHECK(added);

  // Without the model's word (it does not delete Holding(b, x)) so few consistent trials are
  // no evidence for a precondition.
  ActionModel silent = written;
  silent.del.erase(std::remove_if(silent.del.begin(), silent.del.end(),
                                  [&](const model::Literal& l) {
                                    return literalText(ctx.domain, decl, l) == "Holding(b, x)";
                                  }),
                   silent.del.end());
  REQUIRE(silent.del.size() + 1 == written.del.size());
  RefinementProposal without = refine(ctx, lift, silent, outcome);
  bool guessed = false;
  for (const Refinement& c : without.changes) guessed = guessed || c.kind == "added precondition";
  CHECK_FALSE(guessed);
}

// With one consistent trial, the literals the model deletes without requiring may each explain
// some of the failures: the lifts the second arm was not on, and those onto a block another
// stood on (the box lands on the top one). Together they explain all; one alone none.
TEST_CASE("two-arm Lift that succeeded once: the deleted literals that together explain the failures") {
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain storage;
import "std/household.btg";
import "std/dual_arm.btg";
action Lift(a: arm, b: arm, x: bin, s: surface) {
  pre: Holding(a, x), InReach(a, s), InReach(b, s);
  add: On(x, s), HandEmpty(a), HandEmpty(b);
  del: Holding(a, x), Holding(b, x), Clear(s);
  policy: dual_place;
}
tasks Storage {
  objects left, right: arm;
  objects box: bin;
  objects lego, other: block;
  objects table: place;
  init: HandEmpty(left), HandEmpty(right), On(box, table), On(lego, table), On(other, table),
        InReach(left, table), InReach(right, table);
  task hard: goal On(box, lego);
}
)");
  HandRun run(*domain);  // a bin is heavy: one arm cannot carry it
  GroundingContext& ctx = run.ctx;
  const std::uint32_t lift = 0;
  const model::ActionSchema& decl = ctx.schemas[lift].schema.decl;
  const model::ObjectIndex left = run.object("left"), right = run.object("right"),
                           box = run.object("box"), lego = run.object("lego"),
                           other = run.object("other"), table = run.object("table");
  auto liftFrom = [&](bool both_hold, bool lego_clear) {
    std::vector<model::GroundLiteral> start = {
        run.atom("Holding", {left, box}), run.atom("InReach", {left, table}),
        run.atom("InReach", {right, table}), run.atom("On", {lego, table}),
        both_hold ? run.atom("Holding", {right, box}) : run.atom("HandEmpty", {right}),
        lego_clear ? run.atom("On", {other, table}) : run.atom("On", {other, lego})};
    TrialPlan p = run.trial(lift, {left, right, box, lego}, std::move(start));
    p.randomize_others = true;  // the rest as it follows (reach, Clear)
    return p;
  };
  ctx.run({liftFrom(false, true), liftFrom(false, true), liftFrom(true, false),
           liftFrom(true, false), liftFrom(true, true)});
  VerificationOutcome outcome;
  outcome.policy = decl.policies.front();
  RefinementProposal r = refine(ctx, lift, ctx.schemas[lift].schema.given(), outcome);
  INFO(r.why);
  REQUIRE(r.model);
  const std::string text = modelText(ctx.domain, decl, *r.model);
  INFO(text);
  CHECK(text.find("Holding(b, x)") < text.find("add:"));
  CHECK(text.find("Clear(s)") < text.find("add:"));
}

// A pick clears the table only where nothing else stands on it. The model that says it always
// does is contradicted by the trials with a second block beside x; no literal over the
// parameters tells them apart, but the other block on s (On(_, s)) does.
TEST_CASE("Pick whose Clear(s) held only where x stood alone: the add effect is removed") {
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain tidy;
import "std/manipulation.btg";
scene room {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  fixture shelf: place = box(40cm, 40cm, 4cm) at (0.5, 0.5, 0.2);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.15, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, -0.05, 0.02) mass 0.1kg;
}
tasks Tidy in room {
  init: HandEmpty(panda), On(a, table), On(b, table);
  task hold: goal Holding(panda, a);
}
action Pick(r: arm, x: block, s: place) {
  pre: HandEmpty(r), On(x, s);
  add: Holding(r, x), Clear(s);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
)");
  HandRun run(*domain);
  GroundingContext& ctx = run.ctx;
  const std::uint32_t pick = 0;
  const model::ActionSchema& decl = ctx.schemas[pick].schema.decl;
  auto object = [&](const std::string& name) { return run.object(name); };
  auto atom = [&](const std::string& p, std::vector<model::ObjectIndex> args) {
    return run.atom(p, std::move(args));
  };
  const model::ObjectIndex panda = object("panda"), a = object("a"), b = object("b"),
                           table = object("table"), shelf = object("shelf");
  const model::PolicyId policy = decl.policies.front();
  const std::vector<double> defaults = ctx.sampler.incumbent(pick, policy);
  auto pickFrom = [&](model::ObjectIndex x, model::ObjectIndex other, model::ObjectIndex where) {
    TrialPlan p;
    p.schema = pick;
    p.binding = {panda, x, table};
    p.policy = policy;
    p.hyperparameters = defaults;
    // Both blocks are placed: nothing but the reach is left to chance (the tabletop reaches all).
    p.start = {atom("HandEmpty", {panda}), atom("On", {x, table}), atom("On", {other, where})};
    p.purpose = "test";
    return p;
  };
  std::vector<TrialPlan> plans = {pickFrom(a, b, shelf), pickFrom(b, a, shelf)};
  SUBCASE("with a second block on the table in two trials") {
    plans.push_back(pickFrom(a, b, table));
    plans.push_back(pickFrom(b, a, table));
    ctx.run(plans);
    for (std::size_t id : ctx.schemas[pick].trials) {
      std::string problems = ctx.log[id].result.failure_reason;
      for (const std::string& problem : ctx.log[id].result.problems) problems += "; " + problem;
      INFO(problems);
      REQUIRE(ctx.log[id].result.realized);
      REQUIRE(ctx.log[id].result.policy_succeeded);
    }
    const ActionModel written = ctx.schemas[pick].schema.given();
    std::vector<ConditionalEffect> conditional = conditionalEffects(ctx, pick, written);
    REQUIRE(conditional.size() == 1);
    CHECK(literalText(ctx.domain, decl, conditional[0].add) == "Clear(s)");
    CHECK(literalText(ctx.domain, decl, conditional[0].pattern) == "On(_, s)");
    CHECK(conditional[0].evidence.find(
              "ended with Clear(s) in 2/2 trials where no object it does not bind was On(_, s)") !=
          std::string::npos);

    VerificationOutcome outcome;
    outcome.policy = policy;
    outcome.hyperparameters = defaults;
    RefinementProposal r = refine(ctx, pick, written, outcome);
    INFO(r.why);
    REQUIRE(r.model);
    CHECK(modelText(ctx.domain, decl, *r.model).find("add: Holding(r, x);") != std::string::npos);
    bool removed = false, guessed = false;
    for (const Refinement& c : r.changes) {
      removed = removed || (c.kind == "removed add effect" && c.change == "Clear(s)");
      guessed = guessed || c.kind == "added precondition";
    }
    CHECK(removed);
    CHECK_FALSE(guessed);  // with the effect gone, every trial is consistent

    // Nor does verification accept the model.
    CHECK_FALSE(verify(ctx, pick, written).verified);
  }
  SUBCASE("where x always stood alone, the effect stays") {
    ctx.run(plans);
    CHECK(conditionalEffects(ctx, pick, ctx.schemas[pick].schema.given()).empty());
  }
}

// put_inside(r, x, c) takes any surface for c: into a bin it makes In(x, c) true, anywhere else
// it sets x down on c. The effect belongs to c: bin (the proposer's PutInside_bin), and only
// when the other types had a fair chance to show it too.
TEST_CASE("an effect seen only where a parameter was of a narrower type names that type") {
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain storage;
import "std/household.btg";
scene room {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object lego: block = box(2.4cm, 2.4cm, 2.4cm) at (0.45, -0.15, 0.012) mass 0.05kg;
  object brick: block = box(4cm, 4cm, 4cm) at (0.45, 0.15, 0.02) mass 0.1kg;
  object tray: bin = bin(7.5cm, 30cm, 7cm, 1.2cm) at (0.5, 0.35, 0.035) mass 1kg;
}
tasks Store in room {
  init: HandEmpty(panda), On(lego, table), On(brick, table), On(tray, table);
  task store: goal In(lego, tray);
}
action PutInside(r: arm, x: movable, c: surface) { pre: ?; add: ?; del: ?; policy: put_inside; }
)");
  HandRun run(*domain);
  GroundingContext& ctx = run.ctx;
  const std::uint32_t put = 0;
  const model::ActionSchema& decl = ctx.schemas[put].schema.decl;
  const model::ObjectIndex panda = run.object("panda"), lego = run.object("lego"),
                           brick = run.object("brick"), tray = run.object("tray"),
                           table = run.object("table");
  const model::PolicyId policy = decl.policies.front();
  auto putInto = [&](model::ObjectIndex c) {
    TrialPlan p;
    p.schema = put;
    p.binding = {panda, lego, c};
    p.policy = policy;
    p.hyperparameters = ctx.sampler.incumbent(put, policy);
    p.start = {run.atom("Holding", {panda, lego}), run.atom("On", {brick, table}),
               run.atom("On", {tray, table})};
    p.purpose = "test";
    return p;
  };
  model::Literal in;
  in.predicate = *ctx.domain.findPredicate("In");
  for (std::uint32_t param : {1u, 2u}) {
    model::Term t;
    t.kind = model::Term::Kind::Param;
    t.param = param;
    in.args.push_back(t);
  }
  std::vector<TrialPlan> plans = {putInto(tray), putInto(tray), putInto(table), putInto(brick)};
  SUBCASE("four trials of other types never made it true") {
    plans.push_back(putInto(table));
    plans.push_back(putInto(brick));
    ctx.run(plans);
    std::optional<TypedEffect> e = typedEffect(ctx, put, in);
    REQUIRE(e);
    CHECK(e->param == 2);
    CHECK(ctx.domain.nameOf(ctx.domain.types[e->type].name) == "bin");
    CHECK(e->added == 2);
    CHECK(e->others == 4);
    CHECK(e->evidence == "PutInside made In(x, c) true in 2/2 trials where c was a bin and in 0/4 "
                         "where it was not");
  }
  SUBCASE("two trials of other types are not enough to say so") {
    ctx.run(plans);
    CHECK_FALSE(typedEffect(ctx, put, in));
  }
}

TEST_CASE("a copy narrowed to a type is split again for an effect of a narrower type") {
  // PutInside_fixture (split off PutInside for fixtures) puts onto tables and into cabinets.
  // A task needs In(book, cabinet): the copy's copy for containers is asked for it, named after
  // the original; IsOpen(c) is a literal of that copy only (c: fixture has none). Also when the
  // whole schema was refused In(x, c) before (asked for it before the tables had their trials,
  // its verification failed: Tidy Home from absent models, in Simbody): the copy is another
  // hypothesis.
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain tidy;
import "std/household.btg";
scene home {
  robot fetch: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: fixture = box(60cm, 60cm, 4cm) at (0.5, 0, 0.3);
  fixture desk: fixture = box(60cm, 60cm, 4cm) at (0, 0.6, 0.3);
  fixture cabinet: container = box(40cm, 40cm, 40cm) at (0.5, 0.6, 0.2);
  object book: movable = box(12cm, 8cm, 3cm) at (0.5, 0, 0.335) mass 0.3kg;
}
tasks Tidy in home {
  init: HandEmpty(fetch), On(book, table), IsOpen(cabinet);
  task store: goal In(book, cabinet);
}
action PutInside_fixture(r: arm, x: movable, c: fixture) { pre: ?; add: ?; del: ?; policy: put_inside; }
)");
  HandRun run(*domain);
  GroundingContext& ctx = run.ctx;
  const std::uint32_t put = 0;
  ctx.schemas[put].schema.specialized = true;
  const model::ObjectIndex fetch = run.object("fetch"), book = run.object("book"),
                           table = run.object("table"), desk = run.object("desk"),
                           cabinet = run.object("cabinet");
  auto putInto = [&](model::ObjectIndex c) {
    return run.trial(put, {fetch, book, c},
                     {run.atom("Holding", {fetch, book}), run.atom("IsOpen", {cabinet}),
                      run.atom("InReach", {fetch, c})});
  };
  for (std::size_t id : ctx.run({putInto(cabinet), putInto(cabinet), putInto(table), putInto(table),
                                 putInto(desk), putInto(desk)}))
    REQUIRE_MESSAGE(ctx.log[id].result.policy_succeeded, ctx.log[id].result.failure_reason);
  std::string why;
  std::optional<ActionModel> onto = inducedModel(ctx, put, {}, &why);
  REQUIRE_MESSAGE(onto, why);
  ctx.schemas[put].candidate = *onto;
  const PlanCheck check = planAll(ctx, ModelSet::WithCandidates);
  REQUIRE(check.failed.size() == 1);
  SUBCASE("asked for the first time") {}
  SUBCASE("refused of the whole schema before") {
    for (const model::Literal& l : ctx.schemas[put].space.literals)
      if (literalText(ctx.domain, ctx.schemas[put].schema.decl, l) == "In(x, c)")
        ctx.schemas[put].refused_add.push_back(l);
    REQUIRE(ctx.schemas[put].refused_add.size() == 1);
  }
  std::unique_ptr<ModelProposer> proposer = makeContextualProposer();
  proposer->propose(ctx, &check);
  const SchemaState& c = ctx.schemas[run.schema("PutInside_container")];
  REQUIRE(c.candidate);
  const std::string text = modelText(ctx.domain, c.schema.decl, *c.candidate);
  INFO(text);
  CHECK(text.find("In(x, c)") != std::string::npos);
}

// Placing beside another block fails now and then (here: a bad approach height), so no
// literal holds in every consistent trial, and narrowing would ask for a clear table. Where the
// schema was relaxed from Clear(s) (trials placed beside blocks, and a plan needed that), it
// must not come back.
TEST_CASE("narrowing to a situation never adds back a precondition the schema was relaxed from") {
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain tidy;
import "std/manipulation.btg";
scene room {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  fixture shelf: place = box(40cm, 40cm, 4cm) at (0.5, 0.5, 0.2);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.15, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, -0.05, 0.02) mass 0.1kg;
}
tasks Tidy in room {
  init: HandEmpty(panda), On(a, table), On(b, table);
  task put: goal On(a, shelf);
}
action Place(r: arm, x: block, s: place) {
  pre: ?;
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x);
  policy: place_on;
}
)");
  TabletopRules rules;
  rules.good_ranges = {{"place_on", "approach", 0.05, 0.15}};
  HandRun run(*domain, rules);
  GroundingContext& ctx = run.ctx;
  const std::uint32_t place = 0;
  const model::ActionSchema& decl = ctx.schemas[place].schema.decl;
  const model::ObjectIndex panda = run.object("panda"), a = run.object("a"), b = run.object("b"),
                           table = run.object("table"), shelf = run.object("shelf");
  const model::PolicyId policy = decl.policies.front();
  const std::vector<double> good = ctx.sampler.incumbent(place, policy);
  std::vector<double> bad = good;
  bad[0] = 0.19;  // approach, outside the good range
  auto placeOnTable = [&](model::ObjectIndex where_b, const std::vector<double>& hyperparameters) {
    TrialPlan p;
    p.schema = place;
    p.binding = {panda, a, table};
    p.policy = policy;
    p.hyperparameters = hyperparameters;
    p.start = {run.atom("Holding", {panda, a}), run.atom("On", {b, where_b})};
    p.purpose = "test";
    return p;
  };
  std::vector<TrialPlan> plans = {placeOnTable(shelf, good), placeOnTable(shelf, good),
                                  placeOnTable(shelf, good), placeOnTable(table, good),
                                  placeOnTable(table, bad),  placeOnTable(table, bad)};
  VerificationOutcome outcome;
  outcome.policy = policy;
  outcome.hyperparameters = good;
  outcome.trials = ctx.run(plans);
  ActionModel model;
  model.pre = {decl.del.literals.front()};  // Holding(r, x)
  model.add = decl.add.literals;
  model.del = decl.del.literals;
  canonicalize(model);
  auto narrowedBy = [&](const std::string& literal) {
    RefinementProposal r = narrowedToSituation(ctx, place, model, outcome, {});
    for (const Refinement& c : r.changes)
      if (c.kind == "added precondition" && c.change == literal) return true;
    return false;
  };
  CHECK(narrowedBy("Clear(s)"));
  model::Literal clear;  // Clear(s): the s of On(x, s)
  for (const model::Literal& l : model.add)
    if (literalText(ctx.domain, decl, l) == "On(x, s)") clear = l;
  REQUIRE(clear.args.size() == 2);
  clear.predicate = *ctx.domain.findPredicate("Clear");
  clear.args = {clear.args[1]};
  REQUIRE(literalText(ctx.domain, decl, clear) == "Clear(s)");
  ctx.schemas[place].relaxed_away.push_back(clear);
  CHECK_FALSE(narrowedBy("Clear(s)"));
}

// One pour half-fills an empty cup, a second one fills it: two situations of one policy with
// different effects. The verified model of the first stays; the second becomes a variant.
TEST_CASE("a second effect of a verified policy in another situation becomes a variant") {
  Grounded g = ground(R"(
domain pour_twice;
import "std/household.btg";
scene counter {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object milk1: vessel = cylinder(3.5cm, 12cm) at (0.45, -0.2, 0.06) mass 0.3kg;
  object milk2: vessel = cylinder(3.5cm, 12cm) at (0.45, 0.2, 0.06) mass 0.3kg;
  object cup: vessel = cylinder(3.5cm, 12cm) at (0.45, 0, 0.06) mass 0.1kg;
}
tasks Fill in counter {
  init: HandEmpty(panda), On(milk1, table), On(milk2, table), On(cup, table),
        IsFull(milk1), IsFull(milk2), IsEmpty(cup), InReach(panda, table);
  task half: goal IsHalfFull(cup);
  task full: goal IsFull(cup);
}
action Pick(r: arm, x: movable, s: surface) {
  pre: HandEmpty(r), On(x, s), InReach(r, s);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
// Onto the table only: set down on a vessel, a carton needs it clear, which a table with
// things on it is not either, and no written precondition says both.
action Place(r: arm, x: movable, s: place) {
  pre: Holding(r, x), InReach(r, s);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x);
  policy: place_on;
}
action PourInto(r: arm, src: vessel, dst: vessel) {
  pre: ?;
  add: ?;
  del: ?;
  policy: pour_into;
}
)");
  INFO(g.refinements());
  CHECK(g.result.complete);
  bool variant = false;
  for (const Refinement& r : g.result.refinements) variant = variant || r.kind == "added variant";
  CHECK(variant);
  // Both situations are in the grounded system, each verified.
  std::size_t pours = 0;
  for (const GroundedAction& a : g.result.actions)
    if (a.schema.name(*g.result.domain).rfind("PourInto", 0) == 0 &&
        a.status == ActionStatus::Verified)
      ++pours;
  CHECK(pours >= 2);
}

TEST_CASE("a toggle learned one way round is tried the other way when a task needs that") {
  // press_switch switches on what is off and off what is on. Whichever way its first trials
  // taught it, one task needs the other: the action that consumes the literal is tried from
  // starts where it is false, and the other situation becomes a variant.
  for (std::uint64_t seed : {1, 2, 3}) {
    Grounded g = ground(R"(
domain lamps;
import "std/household.btg";
scene room {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture lamp1: device = box(20cm, 20cm, 30cm) at (0.5, -0.2, 0.15) keypoint button = (0, 0, 16cm);
  fixture lamp2: device = box(20cm, 20cm, 30cm) at (0.5, 0.2, 0.15) keypoint button = (0, 0, 16cm);
}
tasks Switch in room {
  init: HandEmpty(panda), InReach(panda, lamp1), InReach(panda, lamp2),
        IsSwitchedOn(lamp1), IsSwitchedOff(lamp2);
  task off: goal IsSwitchedOff(lamp1);
  task on:  goal IsSwitchedOn(lamp2);
  task swap: goal IsSwitchedOff(lamp1), IsSwitchedOn(lamp2);
}
action Press(r: arm, d: device) {
  pre: ?;
  add: ?;
  del: ?;
  policy: press_switch;
}
)", {}, seed);
    INFO("seed " << seed << "\n" << g.refinements());
    CHECK(g.result.complete);
    CHECK(g.result.consistent);
  }
}

TEST_CASE("an effect achieved once for a narrower type is replicated, then learned for that type") {
  // put_inside into an open oven puts the pie in, onto anything else sets it on top. A random
  // start seldom has the oven open, and no literal over c: surface can say "open": the first
  // trial that put the pie in is replicated (same objects, same atoms over them) until the
  // effect is the oven type's, and that copy learns IsOpen(c).
  for (std::uint64_t seed : {1, 2, 3}) {
    Grounded g = ground(R"(
domain oven;
import "std/household.btg";
scene kitchen {
  robot fetch: arm = urdf("robots/fetch.urdf") at (0.35, 0, 0);
  fixture table: fixture = box(60cm, 60cm, 4cm) at (1.0, 0, 0.70) color brown;
  fixture stool: fixture = box(40cm, 40cm, 4cm) at (1.0, 0.8, 0.45) color brown;
  fixture oven: appliance = urdf("robots/fixtures/wall_oven.urdf") at (2.8, 0.5, 0.75);
  object pie: movable = box(7cm, 7cm, 3cm) at (0.95, 0.15, 0.735) mass 0.25kg color yellow;
  object soup: movable = cylinder(3.5cm, 10cm) at (0.95, 0, 0.77) mass 0.4kg color red;
}
tasks Bake in kitchen {
  init: HandEmpty(fetch), InReach(fetch, table), InReach(fetch, oven), InReach(fetch, stool),
        On(pie, table), On(soup, table), IsClosed(oven), IsSwitchedOff(oven);
  task bake: goal In(pie, oven);
}
action Pick(r: arm, x: movable, s: fixture) {
  pre: HandEmpty(r), On(x, s), InReach(r, s);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Open(r: arm, c: appliance) {
  pre: HandEmpty(r), InReach(r, c), IsClosed(c);
  add: IsOpen(c);
  del: IsClosed(c);
  policy: open_door;
}
action PutInside(r: arm, x: movable, c: surface) { pre: ?; add: ?; del: ?; policy: put_inside; }
)", {}, seed);
    INFO("seed " << seed << "\n" << g.refinements());
    CHECK(g.result.complete);
    CHECK(g.result.consistent);
    const std::string oven = g.model("PutInside_appliance");
    CHECK(oven.find("IsOpen(c)") != std::string::npos);
    CHECK(oven.find("add: HandEmpty(r), In(x, c)") != std::string::npos);
  }
}

TEST_CASE("a stale belief is counted over the starts where the model would keep one") {
  // Drive deletes InReach(r, s2), the place it leaves, and navigate_to also makes false every
  // other place the base reached. Starts that reached only s2 are no opportunity to see that:
  // counting them would put the wildcard delete below its 60% bar (2 of 4).
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain rooms;
import "std/household.btg";
scene flat {
  robot fetch: arm = urdf("robots/fetch.urdf") at (0.35, 0, 0);
  fixture table: fixture = box(60cm, 60cm, 4cm) at (1.0, 0, 0.70);
  fixture shelf: fixture = box(60cm, 30cm, 4cm) at (1.0, 1.5, 0.70);
  fixture desk: fixture = box(60cm, 60cm, 4cm) at (-1.0, 0, 0.70);
}
tasks Tour in flat {
  init: HandEmpty(fetch), InReach(fetch, table);
  task shelf: goal InReach(fetch, shelf);
}
action Drive(r: arm, s: fixture, s2: fixture) {
  pre: InReach(r, s2);
  add: InReach(r, s);
  del: InReach(r, s2);
  policy: navigate_to;
}
)");
  HandRun run(*domain);
  GroundingContext& ctx = run.ctx;
  const model::ObjectIndex fetch = run.object("fetch"), table = run.object("table"),
                           shelf = run.object("shelf"), desk = run.object("desk");
  const model::PolicyId policy = ctx.schemas[0].schema.decl.policies.front();
  auto drive = [&](bool also_at_desk) {
    TrialPlan p;
    p.schema = 0;
    p.binding = {fetch, shelf, table};
    p.policy = policy;
    p.start = {run.atom("HandEmpty", {fetch}), run.atom("InReach", {fetch, table})};
    if (also_at_desk) p.start.push_back(run.atom("InReach", {fetch, desk}));
    p.randomize_others = false;
    p.purpose = "test";
    return p;
  };
  std::vector<std::size_t> ids = ctx.run({drive(true), drive(true), drive(false), drive(false)});
  REQUIRE(ids.size() == 4);
  const ActionModel model = ctx.schemas[0].schema.given();
  std::vector<StaleBelief> stale = staleBeliefs(ctx, 0, model, judgeTrials(ctx, 0, model, ids));
  REQUIRE(stale.size() == 1);
  CHECK(modelText(ctx.domain, ctx.schemas[0].schema.decl, ActionModel{{}, {}, {stale.front().pattern}})
            .find("del: InReach(r, _)") != std::string::npos);
  CHECK(stale.front().deleted == 2);
  CHECK(stale.front().opportunities == 2);
}

TEST_CASE("a second holder a place frees stays a stale delete, not a parameter") {
  // place_on by r, from starts where both arms hold x, frees x from both. Holding(_, x) widens
  // the Holding(r, x) the model deletes: a parameter for the second arm would make the action a
  // two-arm place that needs both hands on x, and the typed copies inherit that arm.
  std::shared_ptr<const model::Domain> domain = checkText(R"(
domain pair;
import "std/manipulation.btg";
scene bench {
  robot left: arm = urdf("robots/panda.urdf") at (0, 0.3, 0);
  robot right: arm = urdf("robots/panda.urdf") at (0, -0.3, 0);
  fixture table: place = box(50cm, 80cm, 4cm) at (0.4, 0, -0.02);
  object cube: block = box(4cm, 4cm, 4cm) at (0.4, 0, 0.02) mass 0.1kg;
}
tasks Set in bench {
  init: HandEmpty(left), HandEmpty(right), On(cube, table), Clear(cube), Clear(table),
        InReach(left, table), InReach(right, table);
  task put: goal On(cube, table);
}
)");
  HandRun run(*domain);
  GroundingContext& ctx = run.ctx;
  const std::uint32_t place = run.schema("PlaceOn");
  const model::ObjectIndex left = run.object("left"), right = run.object("right"),
                           cube = run.object("cube"), table = run.object("table");
  const TrialPlan p = run.trial(
      place, {left, cube, table},
      {run.atom("Holding", {left, cube}), run.atom("Holding", {right, cube}),
       run.atom("Clear", {table}), run.atom("Clear", {cube}), run.atom("InReach", {left, table}),
       run.atom("InReach", {right, table}), run.atom("InReach", {left, cube}),
       run.atom("InReach", {right, cube})});
  for (std::size_t id : ctx.run({p, p, p})) {
    const TrialResult& r = ctx.log[id].result;
    REQUIRE_MESSAGE(r.realized, (r.problems.empty() ? "" : r.problems.front()));
    REQUIRE_MESSAGE(r.policy_succeeded, r.failure_reason);
  }
  std::string why;
  std::optional<ActionModel> m = inducedModel(ctx, place, {}, &why);
  REQUIRE_MESSAGE(m, why);
  const model::ActionSchema& decl = ctx.schemas[place].schema.decl;
  const std::string text = modelText(ctx.domain, decl, *m);
  INFO(text);
  CHECK(decl.params.size() == 3);
  CHECK(text.find("Holding(_, x)") != std::string::npos);
  CHECK(text.find("add: On(x, s)") != std::string::npos);
}

const char* kPlaceWhatIsHeld = R"(
domain held;
import "std/manipulation.btg";
scene bench {
  robot arm: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(50cm, 80cm, 4cm) at (0.4, 0, -0.02);
  object cube: block = box(4cm, 4cm, 4cm) at (0.4, -0.1, 0.02) mass 0.1kg;
  object brick: block = box(4cm, 4cm, 4cm) at (0.4, 0.1, 0.02) mass 0.1kg;
}
tasks Set in bench {
  init: HandEmpty(arm), On(cube, table), On(brick, table), Clear(cube), Clear(brick),
        InReach(arm, table);
  task stack: goal On(cube, brick);
}
)";

TEST_CASE("an object held instead of the policy's own is no parameter: that one is probed in the hand") {
  // place_on(r, x, s) sets down whatever the hand holds, where x would go, as in Simbody. Trials
  // whose hand held another object made Holding(r, _) false and On(_, s) true: a parameter x2
  // for it would take x's part, and x would only size the spot (Storage from absent models put
  // the big box on the board with a lego's spot, and the plan failed at run time).
  std::shared_ptr<const model::Domain> domain = checkText(kPlaceWhatIsHeld);
  TabletopRules rules;
  rules.places_what_is_held = true;
  HandRun run(*domain, rules);
  GroundingContext& ctx = run.ctx;
  const std::uint32_t place = run.schema("PlaceOn");
  const model::ObjectIndex arm = run.object("arm"), cube = run.object("cube"),
                           brick = run.object("brick"), table = run.object("table");
  const TrialPlan p = run.trial(
      place, {arm, cube, table},
      {run.atom("Holding", {arm, brick}), run.atom("On", {cube, table}), run.atom("Clear", {cube}),
       run.atom("Clear", {brick}), run.atom("InReach", {arm, table}),
       run.atom("InReach", {arm, cube}), run.atom("InReach", {arm, brick})});
  for (std::size_t id : ctx.run({p, p, p})) {
    const TrialResult& r = ctx.log[id].result;
    REQUIRE_MESSAGE(r.realized, (r.problems.empty() ? "" : r.problems.front()));
    REQUIRE_MESSAGE(r.policy_succeeded, r.failure_reason);
  }
  std::string why;
  inducedModel(ctx, place, {}, &why);
  const SchemaState& s = ctx.schemas[place];
  CHECK(s.schema.decl.params.size() == 3);
  REQUIRE(s.displaced);
  CHECK(literalText(ctx.domain, s.schema.decl, *s.displaced) == "Holding(r, x)");

  // Grounded, the place is probed with its own object in the hand and learns to put that one.
  Grounded g = ground(kPlaceWhatIsHeld, rules);
  INFO(g.refinements());
  const GroundedAction& placed = g.action("PlaceOn");
  CHECK(placed.schema.decl.params.size() == 3);
  CHECK(g.model("PlaceOn").find("add: On(x, s)") != std::string::npos);
  CHECK(g.result.complete);
}

TEST_CASE("a failure only the type of a parameter separates gives a copy narrowed to the other type") {
  // One arm cannot carry a bin (too heavy) and carries any block; no literal says which is
  // which. Place's trials over x: movable fail on the bins, so its model is not verified;
  // Place_block is, in the first cycle. (Without the split at verification, planning asked
  // for On(cube, shelf) two cycles later and the typed effect gave Place_block then.)
  Grounded g = ground(R"(
domain heavy;
import "std/household.btg";
scene bench {
  robot arm: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(50cm, 80cm, 4cm) at (0.4, 0, -0.02);
  fixture shelf: place = box(30cm, 30cm, 4cm) at (0.3, 0.5, 0.2);
  object cube: block = box(4cm, 4cm, 4cm) at (0.4, -0.1, 0.02) mass 0.1kg;
  object crate: bin = box(20cm, 20cm, 10cm) at (0.4, 0.15, 0.05) mass 1kg;
  object tub: bin = box(20cm, 20cm, 10cm) at (0.2, 0.15, 0.05) mass 1kg;
}
tasks Carry in bench {
  init: HandEmpty(arm), On(cube, table), On(crate, table), On(tub, table),
        Clear(cube), Clear(crate), Clear(tub), Clear(shelf), InReach(arm, table), InReach(arm, shelf);
  task shelve: goal On(cube, shelf);
}
action Pick(r: arm, x: movable, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x), InReach(r, s);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Place(r: arm, x: movable, s: surface) {
  pre: ?;
  add: ?;
  del: ?;
  policy: place_on;
}
)");
  INFO(g.refinements());
  CHECK(g.refined("Place", "specialized", "Place_block (x: block)"));
  CHECK(g.action("Place_block").status == ActionStatus::Verified);
  CHECK(g.action("Place").status != ActionStatus::Verified);
  CHECK(g.result.complete);
  CHECK(g.result.feedback_cycles == 0);
}

TEST_CASE("a literal that separates the failures of one type only is added, then freed for the others") {
  // The written Place of pour.btg has no Clear(s). Placed onto a carton with a cup on it, the
  // other carton lands on the cup; onto a table (which is never clear) it lands on the table.
  // No literal separates the failures from every consistent trial, but among the vessels
  // Clear(s) does. With it, Place cannot set anything down on a table, which the hard task
  // needs: a relaxation frees the tables in a copy narrowed to places.
  Grounded g = ground(testing::exampleText("pour.btg"), {}, 9);
  INFO(g.refinements());
  CHECK(g.refined("Place", "added precondition", "Clear(s)"));
  CHECK(g.refined("Place", "specialized", "Place_place (s: place) without Clear(s)"));
  CHECK(g.action("Place").status == ActionStatus::Verified);
  CHECK(g.action("Place_place").status == ActionStatus::Verified);
  CHECK(g.result.complete);
  CHECK(g.result.consistent);
}

TEST_CASE("Pick without InReach: the precondition is added for the object out of reach") {
  std::string blocks = testing::blocksWith("");
  std::string world = blocks.substr(0, blocks.find("tasks Blocks"));  // the scene, not the tasks
  Grounded g = ground(world + R"(
action Pick(r: arm, x: block, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x);
  add: Holding(r, x);
  del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
tasks Reach in table_top {
  init: HandEmpty(panda), On(a, table), On(b, table), On(c, table), On(d, table),
        Clear(a), Clear(b), Clear(c), Clear(d), InReach(panda, a), InReach(panda, b),
        InReach(panda, c), InReach(panda, table);
  task hold: goal Holding(panda, b);
}
)");
  INFO(g.refinements());
  CHECK(g.refined("Pick", "added precondition", "InReach(r, x)"));
  CHECK(g.result.complete);
}

TEST_CASE("Put with a stale On(x, old) belief: a wildcard delete is added") {
  Grounded g = ground(testing::coverWith(R"(
policy pick_and_place(r: arm, x: movable, s: surface) {
  open(r);
  reach(r, x.grasp, 0deg);
  close(r);
  reach(r, above(place_point(x, s), 2cm), 0deg);
  open(r);
}
action Put(r: arm, x: block, s: place) {
  pre: HandEmpty(r), Clear(x), Clear(s);
  add: On(x, s);
  del: Clear(s);
  policy: pick_and_place;
}
)"));
  INFO(g.refinements());
  CHECK(g.refined("Put", "added stale delete", "On(x, _)"));
  CHECK(g.model("Put").find("del: On(x, _)") != std::string::npos);
  CHECK(g.result.complete);
}

}  // namespace
}  // namespace btgc::ground
