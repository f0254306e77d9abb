// Builds model::Domain values in code, for the planner's tests and benchmarks (which must not
// depend on the front end). Literals are written as text: "On(x, y), not Clear(y)" where names
// of action parameters are parameters, `_` is the wildcard, any other name is a constant, and
// "?" alone is a hole. Errors in that text are programming errors: they throw.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "compiler/model/domain.h"

namespace btgc::plan::testing {

using NamedTypes = std::vector<std::pair<std::string, std::string>>;  // {name, type}

class DomainBuilder {
 public:
  explicit DomainBuilder(const std::string& name);

  model::TypeId type(const std::string& name, const std::string& parent = "object");
  model::PredicateId predicate(const std::string& name, const NamedTypes& params);
  model::ActionId action(const std::string& name, const NamedTypes& params,
                         const std::string& pre, const std::string& add, const std::string& del,
                         double cost = 1.0);
  // Objects are given as {name, type}; init as ground literals over them.
  std::uint32_t taskSet(const std::string& name, const NamedTypes& objects,
                        const std::string& init);
  std::uint32_t task(std::uint32_t task_set, const std::string& name, const std::string& goal);

  const model::Domain& domain() const { return d_; }
  model::Domain take() { return std::move(d_); }

 private:
  model::TypeId typeId(const std::string& name) const;
  model::LiteralSet schemaLiterals(const std::string& text, const model::ActionSchema& action);
  std::vector<model::GroundLiteral> groundLiterals(const std::string& text,
                                                   const model::TaskSet& set);
  model::Domain d_;
};

// "On(x, y), not Clear(y)" -> {{"On", {"x", "y"}, false}, {"Clear", {"y"}, true}}.
struct LiteralText {
  std::string predicate;
  std::vector<std::string> args;
  bool negated = false;
};
std::vector<LiteralText> parseLiterals(const std::string& text);

}  // namespace btgc::plan::testing
