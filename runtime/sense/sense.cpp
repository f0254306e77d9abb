#include "runtime/sense/sense.h"

#include <stdexcept>

#include "runtime/sense/household_senses.h"

namespace btgc::sense {

void SenseRegistry::add(SenseDefinition sense) {
  if (!sense.test) throw std::invalid_argument("sense '" + sense.name + "' has no test");
  std::string name = sense.name;
  senses_[name] = std::move(sense);
}

const SenseDefinition* SenseRegistry::find(const std::string& name) const {
  auto it = senses_.find(name);
  return it == senses_.end() ? nullptr : &it->second;
}

std::vector<const SenseDefinition*> SenseRegistry::all() const {
  std::vector<const SenseDefinition*> out;
  for (const auto& [name, sense] : senses_) out.push_back(&sense);
  return out;
}

const SenseRegistry& standardSenses() {
  static const SenseRegistry registry = [] {
    SenseRegistry r;
    addStandardSenses(r);
    addHouseholdSenses(r);
    return r;
  }();
  return registry;
}

// ---------- PredicateSensor

PredicateSensor::PredicateSensor(const model::Domain& domain, const model::TaskSet& set,
                                 const SenseRegistry& registry, SenseTolerances tolerances)
    : domain_(domain), registry_(registry), set_(set), tolerances_(tolerances) {
  by_predicate_.reserve(domain.predicates.size());
  for (const model::Predicate& predicate : domain.predicates) {
    const SenseDefinition* sense = nullptr;
    if (predicate.sense && predicate.sense->sense < domain.senses.size()) {
      sense = registry.find(domain.nameOf(domain.senses[predicate.sense->sense].name));
      // A binding whose arity differs from the implementation cannot be evaluated.
      if (sense && sense->params.size() != predicate.sense->args.size()) sense = nullptr;
    }
    by_predicate_.push_back(sense);
  }
}

std::optional<SenseCall> PredicateSensor::call(model::PredicateId predicate,
                                               const std::vector<model::ObjectIndex>& args) const {
  if (predicate >= by_predicate_.size() || !by_predicate_[predicate]) return std::nullopt;
  const model::SenseBinding& binding = *domain_.predicates[predicate].sense;
  SenseCall call{by_predicate_[predicate], {}};
  for (std::uint32_t param : binding.args) {
    if (param >= args.size() || args[param] >= set_.objects.size()) return std::nullopt;
    const std::uint32_t body = set_.objects[args[param]].scene_body;
    if (body == model::kNone) return std::nullopt;  // a symbolic object has nothing to sense
    call.bodies.push_back(body);
  }
  return call;
}

bool PredicateSensor::evaluate(const sim::World& world, const SenseCall& call) const {
  for (std::size_t i = 0; i < call.bodies.size(); ++i) {
    const model::BodyRole role = world.role(call.bodies[i]);
    const SenseArg want = call.sense->params[i];
    if ((want == SenseArg::Robot) != (role == model::BodyRole::Robot)) return false;
    if (want == SenseArg::Object && role != model::BodyRole::Object) return false;
  }
  return call.sense->test(world, call.bodies, tolerances_);
}

std::optional<bool> PredicateSensor::holds(const sim::World& world, model::PredicateId predicate,
                                           const std::vector<model::ObjectIndex>& args) const {
  const std::optional<SenseCall> c = call(predicate, args);
  if (!c) return std::nullopt;
  return evaluate(world, *c);
}

bool PredicateSensor::diagnose(model::PredicateId predicate,
                               const std::vector<model::ObjectIndex>& args, Span where,
                               DiagnosticSink& diags) const {
  if (call(predicate, args)) return false;
  if (predicate >= domain_.predicates.size()) return true;
  const model::Predicate& p = domain_.predicates[predicate];
  const std::string name = domain_.nameOf(p.name);
  if (!p.sense) {
    diags.report(DiagnosticKind::PredicateNotSensed, where.valid() ? where : p.span, {name}).hint =
        "add `sense <function>(...)` to the predicate's declaration";
    return true;
  }
  const std::string sense_name = domain_.nameOf(domain_.senses[p.sense->sense].name);
  const SenseDefinition* sense = by_predicate_[predicate];
  if (!sense) {
    std::string known;
    for (const SenseDefinition* s : registry_.all()) known += (known.empty() ? "" : ", ") + s->name;
    Diagnostic& d = diags.report(DiagnosticKind::SenseNotImplemented, p.span, {sense_name, known});
    if (const SenseDefinition* other = registry_.find(sense_name)) {
      d.hint = "the runtime's " + sense_name + " takes " + std::to_string(other->params.size()) +
               " arguments";
    }
    return true;
  }
  for (std::uint32_t param : p.sense->args) {
    if (param < args.size() && args[param] < set_.objects.size() &&
        set_.objects[args[param]].scene_body == model::kNone) {
      diags.report(DiagnosticKind::ObjectNotInScene, where.valid() ? where : p.span,
                   {domain_.nameOf(set_.objects[args[param]].name), name});
    }
  }
  return true;
}

}  // namespace btgc::sense
