// A small hand-built Domain for the model's unit tests (the checker's tests build them from
// .btg source instead).
#pragma once

#include "compiler/model/domain.h"

namespace btgc::model::testing {

// object <- surface(top) <- movable(grasp) <- block;  object <- arm.
// On(x: movable, s: surface), Clear(s: surface); action Pick(x: block, s: surface);
// task set T with objects table: surface, a: block, b: block.
inline Domain makeSmallDomain() {
  Domain d;
  d.name = d.symbols.intern("small");
  auto type = [&](const char* name, TypeId parent, std::vector<const char*> kps) {
    Type t;
    t.name = d.symbols.intern(name);
    t.parent = parent;
    for (const char* k : kps) t.keypoints.push_back(d.symbols.intern(k));
    d.types.push_back(t);
    return static_cast<TypeId>(d.types.size() - 1);
  };
  type("object", kNone, {});
  TypeId surface = type("surface", 0, {"top"});
  TypeId movable = type("movable", surface, {"grasp"});
  TypeId block = type("block", movable, {});
  type("arm", 0, {});

  auto param = [&](const char* name, TypeId t) {
    Parameter p;
    p.name = d.symbols.intern(name);
    p.type.object_type = t;
    return p;
  };
  d.predicates.push_back({d.symbols.intern("On"), {param("x", movable), param("s", surface)}, {}, {}});
  d.predicates.push_back({d.symbols.intern("Clear"), {param("s", surface)}, {}, {}});

  ActionSchema pick;
  pick.name = d.symbols.intern("Pick");
  pick.params = {param("x", block), param("s", surface)};
  Literal on{0, {Term{Term::Kind::Param, 0, {}}, Term{Term::Kind::Param, 1, {}}}, false, {}};
  Literal clear{1, {Term{Term::Kind::Param, 0, {}}}, true, {}};
  Literal clear_table{1, {Term{Term::Kind::Constant, 0, d.symbols.intern("table")}}, false, {}};
  Literal on_any{0, {Term{Term::Kind::Param, 0, {}}, Term{Term::Kind::Wildcard, 0, {}}}, false, {}};
  pick.pre.literals = {on, clear};
  pick.add.hole = true;
  pick.del.literals = {on_any, clear_table};
  d.actions.push_back(pick);

  PolicyTemplate grasp;
  grasp.name = d.symbols.intern("grasp");
  grasp.params = {param("x", movable)};
  HyperParam approach;
  approach.name = d.symbols.intern("approach");
  approach.kind = ValueKind::Length;
  approach.range = std::make_pair(0.04, 0.2);
  approach.default_value = 0.1;
  grasp.hyperparams.push_back(approach);
  d.policies.push_back(grasp);
  d.actions[0].policies.push_back(0);

  TaskSet set;
  set.name = d.symbols.intern("T");
  set.objects = {Object{d.symbols.intern("table"), surface, kNone, {}},
                 Object{d.symbols.intern("a"), block, kNone, {}},
                 Object{d.symbols.intern("b"), block, kNone, {}}};
  set.init = {GroundLiteral{0, {1, 0}, false, {}}, GroundLiteral{1, {2}, false, {}}};
  set.tasks.push_back(Task{d.symbols.intern("stack"), {GroundLiteral{0, {1, 2}, false, {}}}, {}});
  d.task_sets.push_back(set);
  return d;
}

}  // namespace btgc::model::testing
