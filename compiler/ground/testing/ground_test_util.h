// Test helpers: a Domain from .btg text (through the real checker, with the stdlib importable),
// the Blocks and Cover task sets as text with their action models replaced, and the examples.
#pragma once

#include <memory>
#include <string>

#include "compiler/model/domain.h"

namespace btgc::ground::testing {

// Checks `text` as the root file "test.btg"; throws with the rendered diagnostics on errors.
std::shared_ptr<const model::Domain> checkText(const std::string& text);

// The Blocks scene, task set and vocabulary (std/manipulation.btg), followed by `actions`.
std::string blocksWith(const std::string& actions);
std::string coverWith(const std::string& actions);

// The text of examples/<name> ("pour.btg").
std::string exampleText(const std::string& name);

}  // namespace btgc::ground::testing
