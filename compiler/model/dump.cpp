// dump(Domain): the stable text form of a checked model (`btgc check --dump=model`). It reads
// like .btg with every name resolved and every quantity in SI, so a golden test shows exactly
// what the checker understood. No spans and no absolute paths: the output is the same on every
// machine.
#include <sstream>

#include "compiler/model/domain.h"

namespace btgc::model {
namespace {

class DomainPrinter {
 public:
  explicit DomainPrinter(const Domain& d) : d_(d) {}

  std::string print() {
    out_ << "domain " << (d_.name.valid() ? d_.nameOf(d_.name) : std::string("<unnamed>")) << "\n";
    for (const Type& t : d_.types) printType(t);
    for (const Sense& s : d_.senses) out_ << "sense " << name(s.name) << params(s.params) << "\n";
    for (const Primitive& p : d_.primitives) {
      out_ << "primitive " << name(p.name) << params(p.params);
      if (p.result) out_ << " -> " << valueKindName(*p.result);
      out_ << "\n";
    }
    for (const Predicate& p : d_.predicates) printPredicate(p);
    for (const ActionSchema& a : d_.actions) printAction(a);
    for (const PolicyTemplate& p : d_.policies) printPolicy(p);
    for (const Scene& s : d_.scenes) printScene(s);
    for (const TaskSet& t : d_.task_sets) printTaskSet(t);
    return out_.str();
  }

 private:
  std::string name(Symbol s) const { return s.valid() ? d_.nameOf(s) : "?"; }
  std::string typeName(TypeId t) const {
    return t < d_.types.size() ? name(d_.types[t].name) : "?";
  }
  std::string paramType(const ParamType& t) const {
    return t.is_object ? typeName(t.object_type) : valueKindName(t.value);
  }
  std::string params(const std::vector<Parameter>& ps) const {
    std::string out = "(";
    for (std::size_t i = 0; i < ps.size(); ++i)
      out += (i ? ", " : "") + name(ps[i].name) + ": " + paramType(ps[i].type);
    return out + ")";
  }
  static std::string number(double v) { return formatQuantity(v, ValueKind::Scalar); }
  static std::string vec(const Vec3& v) {
    return "(" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + ")";
  }

  void printType(const Type& t) {
    out_ << "type " << name(t.name);
    if (t.parent != kNone) out_ << " : " << typeName(t.parent);
    if (!t.keypoints.empty()) {
      out_ << " keypoints(";
      for (std::size_t i = 0; i < t.keypoints.size(); ++i)
        out_ << (i ? ", " : "") << name(t.keypoints[i]);
      out_ << ")";
    }
    out_ << "\n";
  }

  void printPredicate(const Predicate& p) {
    out_ << "predicate " << name(p.name) << params(p.params);
    if (p.sense && p.sense->sense < d_.senses.size()) {
      out_ << " sense " << name(d_.senses[p.sense->sense].name) << "(";
      for (std::size_t i = 0; i < p.sense->args.size(); ++i) {
        std::uint32_t a = p.sense->args[i];
        out_ << (i ? ", " : "") << (a < p.params.size() ? name(p.params[a].name) : "?");
      }
      out_ << ")";
    }
    out_ << "\n";
  }

  void printLiterals(const char* clause, const LiteralSet& set, const ActionSchema& a) {
    out_ << "  " << clause << ":";
    if (set.hole) out_ << " ?";
    for (std::size_t i = 0; i < set.literals.size(); ++i)
      out_ << (i ? ", " : " ") << d_.toString(set.literals[i], a);
    out_ << "\n";
  }

  void printAction(const ActionSchema& a) {
    out_ << "action " << name(a.name) << params(a.params) << " cost " << number(a.cost) << "\n";
    printLiterals("pre", a.pre, a);
    printLiterals("add", a.add, a);
    printLiterals("del", a.del, a);
    out_ << "  policy:";
    for (std::size_t i = 0; i < a.policies.size(); ++i) {
      PolicyId p = a.policies[i];
      out_ << (i ? " | " : " ") << (p < d_.policies.size() ? name(d_.policies[p].name) : "?");
    }
    out_ << "\n";
  }

  std::string expr(const PolicyExpr& e, const PolicyTemplate& p) const {
    auto list = [&](const std::vector<PolicyExpr>& args) {
      std::string out = "(";
      for (std::size_t i = 0; i < args.size(); ++i) out += (i ? ", " : "") + expr(args[i], p);
      return out + ")";
    };
    switch (e.kind) {
      case PolicyExpr::Kind::Quantity: return formatQuantity(e.value, e.quantity);
      case PolicyExpr::Kind::ObjectParam:
        return e.index < p.params.size() ? name(p.params[e.index].name) : "?";
      case PolicyExpr::Kind::HyperParam:
        return e.index < p.hyperparams.size() ? name(p.hyperparams[e.index].name) : "?";
      case PolicyExpr::Kind::Keypoint:
        return (e.index < p.params.size() ? name(p.params[e.index].name) : "?") + "." +
               name(e.keypoint);
      case PolicyExpr::Kind::Call:
        return (e.index < d_.primitives.size() ? name(d_.primitives[e.index].name) : "?") +
               list(e.args);
      case PolicyExpr::Kind::Tuple: return list(e.args);
      case PolicyExpr::Kind::String: return "\"" + e.text + "\"";
    }
    return "?";
  }

  void printPolicy(const PolicyTemplate& p) {
    out_ << "policy " << name(p.name) << params(p.params) << "\n";
    for (const HyperParam& h : p.hyperparams) {
      out_ << "  param " << name(h.name) << ": " << valueKindName(h.kind);
      if (h.range)
        out_ << " in [" << formatQuantity(h.range->first, h.kind) << ", "
             << formatQuantity(h.range->second, h.kind) << "]";
      if (!h.choices.empty()) {
        out_ << " in {";
        for (std::size_t i = 0; i < h.choices.size(); ++i)
          out_ << (i ? ", " : "") << formatQuantity(h.choices[i], h.kind);
        out_ << "}";
      }
      out_ << " = " << formatQuantity(h.default_value, h.kind) << "\n";
    }
    for (const PolicyStep& s : p.steps) {
      out_ << "  "
           << (s.primitive < d_.primitives.size() ? name(d_.primitives[s.primitive].name) : "?")
           << "(";
      for (std::size_t i = 0; i < s.args.size(); ++i) out_ << (i ? ", " : "") << expr(s.args[i], p);
      out_ << ")\n";
    }
  }

  std::string shape(const Shape& s) const {
    switch (s.kind) {
      case Shape::Kind::Box:
        if (s.wall > 0)
          return "bin(" + number(s.size[0]) + ", " + number(s.size[1]) + ", " + number(s.size[2]) +
                 ", " + number(s.wall) + ")";
        return "box(" + number(s.size[0]) + ", " + number(s.size[1]) + ", " + number(s.size[2]) + ")";
      case Shape::Kind::Cylinder:
        return "cylinder(" + number(s.size[0]) + ", " + number(s.size[1]) + ")";
      case Shape::Kind::Sphere: return "sphere(" + number(s.size[0]) + ")";
      case Shape::Kind::Region: return "region(" + number(s.size[0]) + ", " + number(s.size[1]) + ")";
      case Shape::Kind::Urdf: return "urdf(\"" + s.urdf_as_written + "\")";
    }
    return "?";
  }

  void printScene(const Scene& s) {
    static const char* const kRoles[] = {"robot", "fixture", "object"};
    out_ << "scene " << name(s.name) << "\n";
    for (const SceneBody& b : s.bodies) {
      out_ << "  " << kRoles[static_cast<int>(b.role)] << " " << name(b.name) << ": "
           << typeName(b.type) << " = " << shape(b.shape) << " at " << vec(b.pose.position)
           << " yaw " << number(b.pose.yaw) << " mass " << number(b.mass) << " color ("
           << number(b.color[0]) << ", " << number(b.color[1]) << ", " << number(b.color[2])
           << ")";
      for (const auto& [k, offset] : b.keypoints) out_ << " keypoint " << name(k) << " = " << vec(offset);
      for (const BodyProperty& p : b.properties) {
        out_ << " " << name(p.key) << " ";
        if (p.kind == ValueKind::String) out_ << "\"" << p.text << "\"";
        else out_ << formatQuantity(p.value, p.kind);
      }
      out_ << "\n";
    }
  }

  void printTaskSet(const TaskSet& t) {
    out_ << "tasks " << name(t.name);
    if (t.scene < d_.scenes.size()) out_ << " in " << name(d_.scenes[t.scene].name);
    out_ << "\n  objects:";
    for (std::size_t i = 0; i < t.objects.size(); ++i)
      out_ << (i ? ", " : " ") << name(t.objects[i].name) << ": " << typeName(t.objects[i].type);
    out_ << "\n  init:";
    for (std::size_t i = 0; i < t.init.size(); ++i)
      out_ << (i ? ", " : " ") << d_.toString(t.init[i], t);
    out_ << "\n";
    for (const Task& task : t.tasks) {
      out_ << "  task " << name(task.name) << ": goal";
      for (std::size_t i = 0; i < task.goal.size(); ++i)
        out_ << (i ? ", " : " ") << d_.toString(task.goal[i], t);
      out_ << "\n";
    }
  }

  const Domain& d_;
  std::ostringstream out_;
};

}  // namespace

std::string dump(const Domain& domain) { return DomainPrinter(domain).print(); }

}  // namespace btgc::model
