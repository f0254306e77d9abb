// Internal to compiler/check: the properties a scene item may carry after its shape
// (`mass 0.1kg color red yaw 90deg keypoint handle = (0, 0.1m, 0)`). The table in
// scene_properties.cpp is the ONE list of known keys: to teach the checker a new property
// (a drawer's `joint`, a container's `volume`), add a row there; values of rows with target
// Extra land in model::SceneBody::properties for the runtime to read.
#pragma once

#include <string>
#include <vector>

#include "compiler/check/check_context.h"

namespace btgc::check {

struct ScenePropertyRule {
  enum class Target : std::uint8_t { Mass, Yaw, Color, Keypoint, Extra };
  const char* key;
  Target target;
  model::ValueKind kind;  // of the value (Color and Keypoint have their own syntax)
};

const std::vector<ScenePropertyRule>& scenePropertyRules();
const ScenePropertyRule* findScenePropertyRule(const std::string& key);

// Checks `properties` and stores them into `body`. Unknown keys are E055, repeated ones E030.
// Returns the span of the mass value when `mass` was given (an invalid span if the value was
// wrong and has been reported), nullopt when it was not given: objects need one.
std::optional<Span> applySceneProperties(CheckContext& ctx,
                                         const std::vector<ast::SceneProperty>& properties,
                                         model::SceneBody& body);

}  // namespace btgc::check
