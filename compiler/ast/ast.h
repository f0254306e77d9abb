// The AST of one .btg file: a faithful, unresolved picture of the source. Names are plain strings
// with spans; the checker (compiler/check) resolves them into the Domain model (compiler/model).
// Only compiler/parse builds it; nothing here depends on ANTLR.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "compiler/base/source.h"

namespace btgc::ast {

struct Name {
  std::string text;
  Span span;
};

// A comment attached to the declaration that follows it (hover docs, fmt).
struct DocComment {
  std::string text;  // without the // or /* */ markers, lines joined with '\n'
  Span span;
};

// ---------- declarations of the vocabulary

// type block, cube : movable keypoints(grasp, top);
struct TypeDecl {
  std::vector<Name> names;
  std::optional<Name> parent;
  std::vector<Name> keypoints;
  Span span;
};

struct Param {  // x: movable   (also  approach: length  for quantity kinds)
  Name name;
  Name type;
  Span span;
};

// sense resting_on(x: movable, s: surface);   (runtime/sense implements it)
struct SenseDecl {
  Name name;
  std::vector<Param> params;
  Span span;
};

// primitive reach(r: arm, target: point, yaw: angle);
// primitive above(p: point, d: length) -> point;     (a value-returning helper)
struct PrimitiveDecl {
  Name name;
  std::vector<Param> params;
  std::optional<Name> result;
  Span span;
};

// predicate On(x: movable, s: surface) sense resting_on(x, s);
struct SenseBinding {
  Name sense;
  std::vector<Name> args;
  Span span;
};
struct PredicateDecl {
  Name name;
  std::vector<Param> params;
  std::optional<SenseBinding> sense;
  Span span;
};

// ---------- action models

// An argument of a literal: a parameter or object name, or the wildcard `_` (del only).
struct Term {
  Name name;           // "_" for the wildcard
  bool wildcard = false;
};

struct Literal {
  bool negated = false;
  Name predicate;
  std::vector<Term> args;
  Span span;
};

// pre/add/del: either a hole `?`, or a (possibly empty) list of literals.
struct LiteralList {
  bool hole = false;
  std::vector<Literal> literals;
  Span span;  // the whole clause, keyword included
};

struct ActionDecl {
  Name name;
  std::vector<Param> params;
  std::optional<LiteralList> pre, add, del;  // absent clause = empty list
  std::vector<Name> policies;                // policy: top_grasp | side_grasp;
  std::optional<double> cost;                // cost: 2;
  Span cost_span;
  Span span;
};

// ---------- policy templates

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct NumberExpr {   // 4cm, 90deg, 0.1kg, 3  (unit empty when bare)
  double value = 0;
  std::string unit;
  Span span;
};
struct NameExpr {     // r, approach
  Name name;
};
struct KeypointExpr { // x.grasp
  Name object;
  Name keypoint;
  Span span;
};
struct CallExpr {     // above(x.grasp, approach)
  Name callee;
  std::vector<ExprPtr> args;
  Span span;
};
struct TupleExpr {    // (0.5, 0, 0.38)
  std::vector<ExprPtr> elements;
  Span span;
};
struct StringExpr {   // "std/robots/panda.urdf"
  std::string value;
  Span span;
};
struct NegateExpr {   // -0.1
  ExprPtr operand;
  Span span;
};

struct Expr {
  std::variant<NumberExpr, NameExpr, KeypointExpr, CallExpr, TupleExpr, StringExpr, NegateExpr>
      node;
  Span span() const;
};

// param approach: length in [4cm, 20cm] = 10cm;
// param yaw: angle in {0deg, 90deg};
struct HyperParamDecl {
  Name name;
  Name kind;                      // length | angle | mass | duration | scalar | ...
  std::optional<std::pair<ExprPtr, ExprPtr>> range;  // [lo, hi]
  std::vector<ExprPtr> choices;   // {a, b, c}
  ExprPtr default_value;          // = 10cm (may be null)
  Span span;
};

struct PolicyDecl {
  Name name;
  std::vector<Param> params;
  std::vector<HyperParamDecl> hyperparams;
  std::vector<CallExpr> steps;    // primitive calls, in order
  Span span;
};

// ---------- scenes

// A property after the shape: mass 0.1kg, color red, yaw 90deg, keypoint handle = (0, 0.1, 0.2),
// or any other `key value` the world understands (checked by the checker, not the grammar).
struct SceneProperty {
  Name key;
  std::optional<Name> sub_name;  // keypoint <name> = ...
  ExprPtr value;
  Span span;
};

enum class SceneItemKind { Robot, Fixture, Object };

// robot panda: arm = urdf("std/robots/panda.urdf") at (0, 0, 0);
// fixture table: surface = box(1.2m, 0.8m, 4cm) at (0.5, 0, 0.38);
// object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.1, 0.42) mass 0.1kg color red;
struct SceneItem {
  SceneItemKind kind;
  Name name;
  Name type;
  CallExpr shape;               // urdf(...), box(...), cylinder(...), sphere(...), region(...)
  ExprPtr position;             // `at (x, y, z)`; may be null
  std::vector<SceneProperty> properties;
  Span span;
};

struct SceneDecl {
  Name name;
  std::vector<SceneItem> items;
  Span span;
};

// ---------- task sets

struct TaskDecl {
  Name name;
  std::vector<Literal> goal;
  Span span;
};

// tasks Blocks in table_top { objects: x, y: block; init: ...; task easy: goal On(a, b); }
struct ObjectDecl {  // symbolic objects without a body in the scene
  std::vector<Name> names;
  Name type;
  Span span;
};

struct TaskSetDecl {
  Name name;
  std::optional<Name> scene;
  std::vector<ObjectDecl> objects;
  std::vector<Literal> init;
  Span init_span;
  std::vector<TaskDecl> tasks;
  Span span;
};

// ---------- the file

struct ImportDecl {
  std::string path;  // as written, without quotes
  Span span;
};

using Decl = std::variant<TypeDecl, SenseDecl, PrimitiveDecl, PredicateDecl, ActionDecl,
                          PolicyDecl, SceneDecl, TaskSetDecl>;

struct TopLevel {
  Decl decl;
  std::optional<DocComment> doc;
};

// `// btg-allow(W003, W005)` comments: suppress those codes on the comment's line and the next.
struct Suppression {
  std::vector<std::string> codes;
  Span span;
};

struct Comment {  // every comment in the file, in order (fmt preserves them)
  std::string text;  // with its markers
  Span span;
};

struct File {
  FileId file = kNoFile;
  std::optional<Name> domain;  // domain tabletop;
  std::vector<ImportDecl> imports;
  std::vector<TopLevel> decls;
  std::vector<Suppression> suppressions;
  std::vector<Comment> comments;
};

// A stable, indented text dump for golden tests (`btgc check --dump=ast`).
std::string dump(const File& file, const SourceMap& sources);

}  // namespace btgc::ast
