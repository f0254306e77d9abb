// The immutable Domain model: what the checker produces and the planner, the grounding engine,
// the emitters and the runtime consume. Everything is index-based: a PredicateId indexes
// Domain::predicates, an ObjectIndex indexes TaskSet::objects. Names are interned Symbols.
// Spans point back into the SourceMap of the compilation for diagnostics.
//
// A Domain is a value: grounding builds a modified copy (holes filled, models repaired) and
// shares it as std::shared_ptr<const Domain>; nothing mutates a Domain after it is built.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/base/source.h"
#include "compiler/base/symbol.h"

namespace btgc::model {

using TypeId = std::uint32_t;
using PredicateId = std::uint32_t;
using ActionId = std::uint32_t;
using PolicyId = std::uint32_t;
using SenseId = std::uint32_t;
using PrimitiveId = std::uint32_t;
using ObjectIndex = std::uint32_t;  // into TaskSet::objects
inline constexpr std::uint32_t kNone = ~std::uint32_t{0};

// ---------- types

// The built-in root object type is `object` (TypeId 0). Every declared type derives from it.
struct Type {
  Symbol name;
  TypeId parent = kNone;           // kNone only for `object`
  std::vector<Symbol> keypoints;   // declared on this type; see Domain::hasKeypoint
  Span span;
};

// Kinds of non-object values (policy parameters, primitive arguments, scene properties).
// Quantities are stored in SI units: m, rad, kg, s.
enum class ValueKind : std::uint8_t { Scalar, Length, Angle, Mass, Duration, Point, String };
const char* valueKindName(ValueKind kind);  // "length"
const char* siUnit(ValueKind kind);         // "m", "rad", "kg", "s"; "" for other kinds
// "0.1m", "1.5708rad", "0.1kg", "2s", "3": a value in SI with its unit (dumps, messages).
std::string formatQuantity(double si_value, ValueKind kind);

// A parameter type is an object type or a value kind.
struct ParamType {
  bool is_object = true;
  TypeId object_type = 0;
  ValueKind value = ValueKind::Scalar;
};

struct Parameter {
  Symbol name;
  ParamType type;
  Span span;
};

// ---------- senses, primitives, predicates

struct Sense {          // implemented by runtime/sense
  Symbol name;
  std::vector<Parameter> params;  // object-typed
  Span span;
};

struct Primitive {      // implemented by runtime/arm
  Symbol name;
  std::vector<Parameter> params;
  std::optional<ValueKind> result;  // a value-returning helper such as above(p, d) -> point
  Span span;
};

struct SenseBinding {
  SenseId sense = kNone;
  std::vector<std::uint32_t> args;  // predicate parameter index for each sense parameter
};

struct Predicate {
  Symbol name;
  std::vector<Parameter> params;   // object-typed
  std::optional<SenseBinding> sense;
  Span span;
};

// ---------- action models

// An argument inside an action schema's literal.
struct Term {
  enum class Kind : std::uint8_t { Param, Constant, Wildcard } kind = Kind::Param;
  std::uint32_t param = 0;  // Kind::Param: index into ActionSchema::params
  Symbol constant;          // Kind::Constant: an object name, resolved per task set
};

struct Literal {
  PredicateId predicate = kNone;
  std::vector<Term> args;
  bool negated = false;
  Span span;
};

// The same predicate over the same terms (a parameter or a constant, which one); the sign and
// the spans are not compared.
bool sameAtomPattern(const Literal& a, const Literal& b);

// pre/add/del: a hole (`?`, to be proposed by grounding) or a list of literals.
struct LiteralSet {
  bool hole = false;
  std::vector<Literal> literals;
  Span span;
};

struct ActionSchema {
  Symbol name;
  std::vector<Parameter> params;   // object-typed
  LiteralSet pre, add, del;
  std::vector<PolicyId> policies;  // candidate templates, in the order written
  double cost = 1.0;
  Span span;
};

// ---------- policy templates

struct PolicyExpr {
  enum class Kind : std::uint8_t {
    Quantity,    // value (SI) of kind `quantity`
    ObjectParam, // index into PolicyTemplate::params
    HyperParam,  // index into PolicyTemplate::hyperparams
    Keypoint,    // keypoint `keypoint` of object parameter `index`
    Call,        // value-returning primitive `index` applied to args
    Tuple,       // args are the elements (e.g. a point literal)
    String,
  } kind = Kind::Quantity;
  double value = 0;
  ValueKind quantity = ValueKind::Scalar;
  std::uint32_t index = 0;
  Symbol keypoint;
  std::string text;                // Kind::String
  std::vector<PolicyExpr> args;
  ValueKind result = ValueKind::Scalar;  // the checked kind of this expression (objects: n/a)
  Span span;
};

struct HyperParam {
  Symbol name;
  ValueKind kind = ValueKind::Scalar;
  std::optional<std::pair<double, double>> range;  // [lo, hi] in SI
  std::vector<double> choices;                     // {a, b, c} in SI
  double default_value = 0;                        // SI; defaults to range midpoint / first choice
  Span span;
};

struct PolicyStep {
  PrimitiveId primitive = kNone;
  std::vector<PolicyExpr> args;
  Span span;
};

struct PolicyTemplate {
  Symbol name;
  std::vector<Parameter> params;  // object-typed
  std::vector<HyperParam> hyperparams;
  std::vector<PolicyStep> steps;
  Span span;
};

// ---------- scenes

using Vec3 = std::array<double, 3>;

struct Shape {
  enum class Kind : std::uint8_t { Box, Cylinder, Sphere, Region, Urdf } kind = Kind::Box;
  Vec3 size{0, 0, 0};    // box: x, y, z; cylinder: radius, height, 0; sphere: radius; region: x, y
  // Box only: > 0 for an open-top bin, `bin(x, y, z, wall)` — a floor and four walls this thick
  // inside the box's outline; everything that reads the outline (tops, footprints, grasps)
  // treats it as the box (docs/decisions/013-movable-containers.md).
  double wall = 0;
  std::string urdf_path; // Kind::Urdf: resolved path of the file
  std::string urdf_as_written;  // Kind::Urdf: the path in the source (stable across machines)
};

struct Pose {
  Vec3 position{0, 0, 0};
  double yaw = 0;        // rad, about +z
};

enum class BodyRole : std::uint8_t { Robot, Fixture, Object };

// A property of a body that the world understands beyond shape, pose and mass
// (e.g. joint = "slider", open_fraction = 0.2, volume = 0.25). Values are SI or text.
struct BodyProperty {
  Symbol key;
  double value = 0;
  ValueKind kind = ValueKind::Scalar;
  std::string text;
  Span span;
};

struct SceneBody {
  Symbol name;
  TypeId type = 0;
  BodyRole role = BodyRole::Object;
  Shape shape;
  Pose pose;
  double mass = 0;                       // kg; 0 for static fixtures and robots
  std::array<float, 3> color{0.7f, 0.7f, 0.7f};
  std::vector<std::pair<Symbol, Vec3>> keypoints;  // body-frame offsets declared in the scene
  std::vector<BodyProperty> properties;
  Span span;
};

struct Scene {
  Symbol name;
  std::vector<SceneBody> bodies;
  Span span;
};

// ---------- task sets

struct Object {
  Symbol name;
  TypeId type = 0;
  std::uint32_t scene_body = kNone;  // index into Scene::bodies, kNone for symbolic objects
  Span span;
};

struct GroundLiteral {
  PredicateId predicate = kNone;
  std::vector<ObjectIndex> args;
  bool negated = false;
  Span span;
};

struct Task {
  Symbol name;
  std::vector<GroundLiteral> goal;
  Span span;
};

struct TaskSet {
  Symbol name;
  std::uint32_t scene = kNone;        // index into Domain::scenes
  std::vector<Object> objects;        // the scene's bodies first, then symbolic objects
  std::vector<GroundLiteral> init;    // closed world: atoms not listed are false
  std::vector<Task> tasks;
  Span span;

  std::optional<ObjectIndex> findObject(Symbol name) const;
};

// A number written without a unit where a quantity is expected (`0.05` for a length). The model
// stores SI values, which no longer show this, so the checker records it here; lint reports W010.
struct BareNumber {
  double value = 0;
  ValueKind expected = ValueKind::Length;
  Span span;
};

// ---------- the domain

struct Domain {
  Symbol name;
  SymbolTable symbols;
  std::vector<Type> types;               // types[0] is `object`
  std::vector<Sense> senses;
  std::vector<Primitive> primitives;
  std::vector<Predicate> predicates;
  std::vector<ActionSchema> actions;
  std::vector<PolicyTemplate> policies;
  std::vector<Scene> scenes;
  std::vector<TaskSet> task_sets;
  std::vector<BareNumber> bare_numbers;  // for lint (W010), in source order

  const std::string& nameOf(Symbol s) const { return symbols.name(s); }
  bool isSubtype(TypeId sub, TypeId super) const;   // reflexive
  // Keypoints of a type include those of its ancestors.
  bool hasKeypoint(TypeId type, Symbol keypoint) const;
  std::optional<TypeId> findType(std::string_view name) const;
  std::optional<PredicateId> findPredicate(std::string_view name) const;
  std::optional<ActionId> findAction(std::string_view name) const;
  std::optional<PolicyId> findPolicy(std::string_view name) const;
  std::optional<std::uint32_t> findTaskSet(std::string_view name) const;
  // Objects of a task set whose type is `type` or a subtype of it, in index order.
  std::vector<ObjectIndex> objectsOfType(const TaskSet& set, TypeId type) const;
  // How `action` calls `policy`: for each policy parameter, the index of the action parameter of
  // the same name (policies bind by name). nullopt if a name is missing or a type incompatible.
  std::optional<std::vector<std::uint32_t>> policyArguments(const ActionSchema& action,
                                                            const PolicyTemplate& policy) const;

  // "On(a, b)" / "not Clear(x)" renderings used by diagnostics, emitters and reports.
  std::string toString(const GroundLiteral& lit, const TaskSet& set) const;
  std::string toString(const Literal& lit, const ActionSchema& action) const;
};

// A stable text dump for golden tests (`btgc check --dump=model`).
std::string dump(const Domain& domain);

}  // namespace btgc::model
