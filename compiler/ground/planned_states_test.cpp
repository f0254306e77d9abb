// The plans' own states as trial starts (planned_states.h).
#include "compiler/ground/planned_states.h"

#include <algorithm>
#include <random>
#include <set>

#include <doctest/doctest.h>

#include "compiler/ground/start_states.h"
#include "compiler/ground/testing/fake_trial_runner.h"
#include "compiler/ground/testing/ground_test_util.h"
#include "compiler/ground/testing/tabletop_world.h"

namespace btgc::ground {
namespace {

const char* kBlocksWritten = R"(
action Pick(r: arm, x: block, s: surface) {
  pre: HandEmpty(r), On(x, s), Clear(x); add: Holding(r, x); del: HandEmpty(r), On(x, s);
  policy: top_grasp;
}
action Stack(r: arm, x: block, s: block) {
  pre: Holding(r, x), Clear(s); add: On(x, s), HandEmpty(r); del: Holding(r, x), Clear(s);
  policy: place_on;
}
)";

// Blocks with written models, grounded against the tabletop world.
struct BlocksContext {
  std::shared_ptr<const model::Domain> d = testing::checkText(testing::blocksWith(kBlocksWritten));
  testing::TabletopWorld world{*d, {}};
  testing::FakeTrialRunner runner{world};
  GroundOptions options;
  GroundingContext ctx{*d, runner, options, nullptr};
};

TEST_CASE_FIXTURE(BlocksContext,
                  "the states the verified actions lead to from init join the pool as reachable starts") {
  CHECK(addPlannedStates(ctx) == 0);  // nothing verified yet: nothing to predict

  for (SchemaState& s : ctx.schemas)
    s.verified = Verified{s.schema.given(), s.schema.decl.policies.front(), {}, false};
  const std::size_t before = ctx.pool.size();
  PlannedStatesOptions one_step;
  one_step.depth = 1;
  // From the init (panda's hand empty, a, b, c, d on the table): one Pick per block.
  CHECK(addPlannedStates(ctx, one_step) == 4);
  REQUIRE(ctx.pool.size() == before + 4);
  const model::TaskSet& set = ctx.taskSet(0);
  const Atom holding_a{*d->findPredicate("Holding"),
                       {*set.findObject(d->symbols.find("panda")), *set.findObject(d->symbols.find("a"))}};
  const PoolState* after_pick_a = nullptr;
  for (std::size_t i = before; i < ctx.pool.size(); ++i)
    if (ctx.pool[i].state.holds(holding_a)) after_pick_a = &ctx.pool[i];
  REQUIRE(after_pick_a != nullptr);
  CHECK(after_pick_a->reachable);
  CHECK_FALSE(after_pick_a->sensed);
  CHECK(after_pick_a->origin == "after Pick(panda, a, table)");
  CHECK(after_pick_a->made_true == std::vector<Atom>{holding_a});
  const Atom on_a{*d->findPredicate("On"),
                  {*set.findObject(d->symbols.find("a")), *set.findObject(d->symbols.find("table"))}};
  CHECK_FALSE(after_pick_a->state.holds(on_a));

  // Deeper: Stack after Pick, and nothing is added twice.
  const std::size_t deeper = addPlannedStates(ctx);
  CHECK(deeper > 0);
  bool stacked = false;
  for (const PoolState& p : ctx.pool) stacked = stacked || p.origin.find(", Stack(") != std::string::npos;
  CHECK(stacked);
  CHECK(addPlannedStates(ctx) == 0);
}

TEST_CASE_FIXTURE(BlocksContext,
                  "a policy that never ran through starts where another action left its objects, and in the init") {
  const model::TaskSet& set = ctx.taskSet(0);
  auto object = [&](const char* name) { return *set.findObject(d->symbols.find(name)); };
  const Atom holding_a{*d->findPredicate("Holding"), {object("panda"), object("a")}};
  // The end of a Pick trial: a in the hand, the rest as in the init.
  State after_pick = ctx.pool.front().state;
  after_pick.erase(Atom{*d->findPredicate("HandEmpty"), {object("panda")}});
  after_pick.erase(Atom{*d->findPredicate("On"), {object("a"), object("table")}});
  after_pick.insert(holding_a);
  REQUIRE(ctx.addPool(0, after_pick, "end of trial 3", true, {holding_a}));

  StartQuery q;
  q.schema = 1;  // Stack(r, x, s)
  REQUIRE(ctx.schemas[q.schema].schema.name(ctx.domain) == "Stack");
  q.count = 1;
  q.random_fraction = 0;
  std::mt19937_64 rng(1);
  const std::vector<Start> usual = chooseStarts(ctx, q, rng);
  REQUIRE(usual.size() == 1);
  CHECK(usual.front().origin == "init");  // reachable first
  q.created_first = true;
  const std::vector<Start> created = chooseStarts(ctx, q, rng);
  REQUIRE(created.size() == 1);
  CHECK(created.front().origin == "end of trial 3");
  const std::vector<model::ObjectIndex>& b = created.front().binding;
  CHECK(std::find(b.begin(), b.end(), object("a")) != b.end());  // it names what the hand holds

  // Every other pick is the tasks' own state, however many situations others created: a
  // two-arm lift that never ran through needs both hands empty, which no other trial made.
  for (const char* x : {"b", "c"}) {
    State after = ctx.pool.front().state;
    const Atom holding{holding_a.predicate, {object("panda"), object(x)}};
    after.erase(Atom{*d->findPredicate("HandEmpty"), {object("panda")}});
    after.erase(Atom{*d->findPredicate("On"), {object(x), object("table")}});
    after.insert(holding);
    REQUIRE(ctx.addPool(0, after, std::string("end of a pick of ") + x, true, {holding}));
  }
  q.count = 2;
  const std::vector<Start> both = chooseStarts(ctx, q, rng);
  REQUIRE(both.size() == 2);
  CHECK(both[0].origin != "init");
  CHECK(both[1].origin == "init");
}

TEST_CASE_FIXTURE(BlocksContext,
                  "a relaxation's starts spread over the types of the literal's parameter") {
  const model::TaskSet& set = ctx.taskSet(0);
  const model::ObjectIndex table = *set.findObject(d->symbols.find("table"));
  StartQuery q;
  q.schema = 0;  // Pick(r, x, s): s is the table (a place) or one of four blocks
  REQUIRE(ctx.schemas[q.schema].schema.name(ctx.domain) == "Pick");
  q.count = 8;
  auto onTheTable = [&](const std::vector<Start>& starts) {
    return std::count_if(starts.begin(), starts.end(),
                         [&](const Start& st) { return st.binding[2] == table; });
  };
  std::mt19937_64 rng(1);
  // Objects not yet tried come first, so the blocks take most starts.
  CHECK(onTheTable(chooseStarts(ctx, q, rng)) <= 2);
  q.balance_types = {2};
  CHECK(onTheTable(chooseStarts(ctx, q, rng)) == 4);  // as many places as blocks
  // More trials for one type (a relaxation that came close for it): every start binds a place.
  q.balance_types.clear();
  q.param_types = {{2, set.objects.at(table).type}};
  CHECK(onTheTable(chooseStarts(ctx, q, rng)) == 8);
}

TEST_CASE_FIXTURE(BlocksContext,
                  "a literal no set-up managed and no state agrees with makes a start come last") {
  const model::TaskSet& set = ctx.taskSet(0);
  auto object = [&](const char* name) { return *set.findObject(d->symbols.find(name)); };
  const model::PredicateId on = *d->findPredicate("On");
  // Set-ups asked for a on the table, on b and on c, and failed. a stands on the table in the
  // init, so only "on b" and "on c" are in doubt.
  for (const char* s : {"table", "b", "c"})
    ctx.unrealized.insert({0, Atom{on, {object("a"), object(s)}}, false});
  StartQuery q;
  q.schema = 0;  // Pick(r, x, s) with x = a, from starts where On(x, s) holds
  q.partial = {model::kNone, object("a"), model::kNone};
  q.holds = {model::Literal{on, {model::Term{model::Term::Kind::Param, 1, {}},
                                 model::Term{model::Term::Kind::Param, 2, {}}}, false, {}}};
  q.count = 2;
  q.random_fraction = 1;
  std::mt19937_64 rng(1);
  const std::vector<Start> starts = chooseStarts(ctx, q, rng);
  REQUIRE(starts.size() == 2);
  std::set<model::ObjectIndex> supports;
  for (const Start& st : starts) supports.insert(st.binding[2]);
  CHECK(supports == std::set<model::ObjectIndex>{object("table"), object("d")});
}

}  // namespace
}  // namespace btgc::ground
