#include "runtime/bt/symbolic_backend.h"

#include <doctest/doctest.h>

#include "runtime/bt/test_support.h"
#include "runtime/bt/trace.h"

namespace btgc::bt {
namespace {

using namespace testing;

enum : std::uint32_t { On, Clear, HandEmpty, Holding };  // predicates
enum : std::uint32_t { Pick, Stack };                    // actions
enum : model::ObjectIndex { panda, a, b, table };        // objects

// One-block Blocks: put a on b. The tree is what BT expansion builds for On(a, b).
struct Blocks {
  NamedDomain names{
      {"On", "Clear", "HandEmpty", "Holding"}, {"Pick", "Stack"}, {"panda", "a", "b", "table"}};
  SymbolicModel model;

  AtomId at(std::uint32_t predicate, std::vector<model::ObjectIndex> args) {
    return model.atoms.intern(GroundAtom{predicate, std::move(args)});
  }

  Blocks() {
    model.names = names.names();
    model.actions.push_back(
        GroundActionModel{Pick,
                          {panda, a, table},
                          {at(HandEmpty, {panda}), at(On, {a, table}), at(Clear, {a})},
                          {},
                          {at(Holding, {panda, a})},
                          {at(HandEmpty, {panda}), at(On, {a, table})}});
    model.actions.push_back(GroundActionModel{Stack,
                                              {panda, a, b},
                                              {at(Holding, {panda, a}), at(Clear, {b})},
                                              {},
                                              {at(On, {a, b}), at(HandEmpty, {panda})},
                                              {at(Holding, {panda, a}), at(Clear, {b})}});
  }

  SymbolicState init() {
    return SymbolicState({at(HandEmpty, {panda}), at(On, {a, table}), at(On, {b, table}),
                          at(Clear, {a}), at(Clear, {b})});
  }

  model::BtNode tree() const {
    return rfb(
        {cond(On, {a, b}), rseq({rfb({cond(Holding, {panda, a}),
                                      rseq({cond(HandEmpty, {panda}), cond(On, {a, table}),
                                            cond(Clear, {a}), act(Pick, {panda, a, table})})}),
                                 cond(Clear, {b}), act(Stack, {panda, a, b})})});
  }

  std::vector<std::string> events(const SymbolicBackend& backend) const {
    static const char* kinds[] = {"start", "success", "failure", "halt"};
    std::vector<std::string> out;
    for (const ActionEvent& e : backend.events()) {
      out.push_back("t" + std::to_string(e.tick) + " " + kinds[int(e.kind)] + " " +
                    leafLabel(act(e.action, e.args), model.names));
    }
    return out;
  }
};

TEST_CASE("symbolic execution of a planned tree applies each action's add and delete") {
  Blocks w;
  SymbolicBackend backend(w.model, w.init());
  const RunResult result = run(Tree(w.tree(), w.model.names), backend);
  CHECK(result.status == NodeStatus::Success);
  CHECK(result.ticks == 3);
  CHECK(w.events(backend) == std::vector<std::string>{"t1 start Pick(panda, a, table)",
                                                      "t2 success Pick(panda, a, table)",
                                                      "t2 start Stack(panda, a, b)",
                                                      "t3 success Stack(panda, a, b)"});
  CHECK(backend.state() == SymbolicState({w.at(HandEmpty, {panda}), w.at(On, {b, table}),
                                          w.at(Clear, {a}), w.at(On, {a, b})}));
}

TEST_CASE("the number of RUNNING ticks per action is configurable") {
  Blocks w;
  SymbolicOptions options;
  options.running_ticks = 4;
  SymbolicBackend backend(w.model, w.init(), options);
  const RunResult result = run(Tree(w.tree()), backend);
  CHECK(result.status == NodeStatus::Success);
  CHECK(result.ticks == 9);  // 1 + 4 for Pick (Stack starts on the tick Pick completes) + 4
  SymbolicOptions instant;
  instant.running_ticks = 0;
  SymbolicBackend backend0(w.model, w.init(), instant);
  CHECK(run(Tree(w.tree()), backend0).ticks == 1);
}

TEST_CASE("a disturbed run recovers through reactivity: the block taken away is picked again") {
  Blocks w;
  // After tick 2 (Stack is RUNNING) the other agent takes a out of the hand onto the table.
  Disturbance other;
  other.script = {{2, w.at(Holding, {panda, a}), false},
                  {2, w.at(HandEmpty, {panda}), true},
                  {2, w.at(On, {a, table}), true}};
  SymbolicBackend backend(w.model, w.init(), {}, other);
  Tree tree(w.tree(), w.model.names);
  CompactTrace trace;
  const RunResult result = run(tree, backend, {}, &trace);
  CHECK(result.status == NodeStatus::Success);
  CHECK(w.events(backend) ==
        std::vector<std::string>{"t1 start Pick(panda, a, table)",
                                 "t2 success Pick(panda, a, table)", "t2 start Stack(panda, a, b)",
                                 "t3 start Pick(panda, a, table)", "t3 halt Stack(panda, a, b)",
                                 "t4 success Pick(panda, a, table)", "t4 start Stack(panda, a, b)",
                                 "t5 success Stack(panda, a, b)"});
  // Tick 3: Holding fails, Pick starts, and the outer ReactiveSequence halts the running Stack
  // (the inner nodes show RUNNING again: they were reset to IDLE while Stack ran).
  const std::string tick3 = trace.text().substr(trace.text().find("\n3: "));
  CHECK(tick3.substr(0, tick3.find('\n', 1)) ==
        "\n3: On(a, b):FAILURE ReactiveFallback#3:RUNNING Holding(panda, a):FAILURE "
        "ReactiveSequence#5:RUNNING HandEmpty(panda):SUCCESS On(a, table):SUCCESS "
        "Clear(a):SUCCESS Pick(panda, a, table):RUNNING Stack(panda, a, b):HALTED");
  CHECK(backend.state().has(w.at(On, {a, b})));
}

TEST_CASE("a disturbance the tree cannot undo makes it fail, with the reason") {
  Blocks w;
  Disturbance other;
  other.script = {{1, w.at(Clear, {b}), false}};  // something is put on b while a is picked
  SymbolicBackend backend(w.model, w.init(), {}, other);
  CHECK(run(Tree(w.tree()), backend).status == NodeStatus::Failure);

  // An action started where its precondition does not hold fails at once and says why.
  SymbolicBackend fresh(w.model, w.init());
  Tree stack_only(seq({act(Stack, {panda, a, b})}), w.model.names);
  RunContext context(stack_only, fresh);
  CHECK(context.tickOnce() == NodeStatus::Failure);
  CHECK(context.lastChanges()[1].reason == "precondition Holding(panda, a) does not hold");
  // An action without a ground model fails too.
  Tree unknown(seq({act(Stack, {panda, b, a})}), w.model.names);
  RunContext context2(unknown, fresh);
  CHECK(context2.tickOnce() == NodeStatus::Failure);
  CHECK(context2.lastChanges()[1].reason == "no ground model for this action");
}

TEST_CASE("negative preconditions and closed-world conditions") {
  SymbolicModel m;
  const AtomId busy = m.atoms.intern({0, {0}});
  const AtomId done = m.atoms.intern({1, {0}});
  m.actions.push_back(GroundActionModel{0, {0}, {}, {busy}, {done}, {}});
  SymbolicBackend idle(m, SymbolicState{});
  CHECK(run(Tree(seq({act(0, {0}), cond(1, {0}), notCond(2, {5})})), idle).status ==
        NodeStatus::Success);
  SymbolicBackend occupied(m, SymbolicState({busy}));
  CHECK(run(Tree(seq({act(0, {0})})), occupied).status == NodeStatus::Failure);
}

TEST_CASE("random disturbances are reproducible from the seed") {
  Blocks w;
  auto events = [&](std::uint64_t seed) {
    Disturbance other;
    other.random_atoms = {w.at(Clear, {a}), w.at(Holding, {panda, a}), w.at(HandEmpty, {panda})};
    other.flip_probability = 0.3;
    other.max_random_flips = 4;
    other.seed = seed;
    SymbolicBackend backend(w.model, w.init(), {}, other);
    RunOptions options;
    options.max_time = 2;
    run(Tree(w.tree()), backend, options);
    return w.events(backend);
  };
  CHECK(events(7) == events(7));
  CHECK(events(7) != events(8));
}

}  // namespace
}  // namespace btgc::bt
