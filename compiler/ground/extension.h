// A parameter for a derived schema, from the contrast of its trials.
//
// A schema derived from a policy template has the template's parameters only. What decides
// whether the policy works can be a condition over an object it does not receive: pour_into(r,
// src, dst) works where dst stands on a surface the arm reaches. No literal over the parameters
// says that, so the refiner finds nothing. A pattern with one `_` that held at the start of every
// consistent trial, naming exactly one object there (On(dst, _)), gives that object; a literal
// over it and the parameters that held at the start of every consistent trial and was false at
// the start of inconsistent ones (InReach(r, _)) is the evidence that it matters.
#pragma once

#include <optional>
#include <string>

#include "compiler/ground/contrast.h"
#include "compiler/ground/grounding_context.h"

namespace btgc::ground {

struct ParameterExtension {
  Pattern pattern;           // over the parameters and one `_`: the object of the new parameter
  model::Literal condition;  // over the parameters and the new one (its index: params.size())
  std::size_t consistent = 0, inconsistent = 0, separated = 0;
};

std::optional<ParameterExtension> separatingExtension(const GroundingContext& ctx,
                                                      std::uint32_t schema,
                                                      const std::vector<JudgedTrial>& judged);

}  // namespace btgc::ground
