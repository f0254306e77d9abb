// A cache of verified actions, so that re-grounding after a small edit redoes only what changed.
//
// The key of a schema is a content hash of everything its verification depends on: the action
// declaration as written (holes included), the text of each policy template it may use, the
// predicates of its literal space with their senses, the scene its task sets run in, and the
// vocabulary the task sets use. Editing one policy template therefore invalidates exactly the
// actions that list it. The value is the verified model, template and hyperparameters (and, for
// a schema derived from a template, the parameters it ended up with).
//
// Stored as JSON in the output directory (DIR/cache.json), written atomically.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/ground/grounding_context.h"

namespace btgc::ground {

struct CachedAction {
  std::vector<model::Parameter> params;  // the schema's parameters when it was verified
  Verified verified;
  TrialStats stats;
};

class VerifiedCache {
 public:
  VerifiedCache() = default;
  // Reads `text` (the file's content); false (and `error`) when it is not a cache file.
  bool parse(const std::string& text, std::string* error);
  std::string serialize() const;

  // Looks a key up for a schema of `domain` (names are resolved against it).
  std::optional<CachedAction> find(const std::string& key, const model::Domain& domain,
                                   const Schema& schema) const;
  void put(const std::string& key, const model::Domain& domain, const Schema& schema,
           const CachedAction& action);

  std::size_t size() const { return entries_.size(); }
  std::size_t hits = 0, misses = 0;

 private:
  std::map<std::string, std::string> entries_;  // key -> JSON text of the entry
};

// The content hash of a schema in its context (hex).
std::string cacheKey(const GroundingContext& ctx, std::uint32_t schema);

// Stable text of a policy template, for keys and the report: name, parameters, hyperparameters
// with their ranges, steps.
std::string policyFingerprint(const model::Domain& domain, const model::PolicyTemplate& policy);

}  // namespace btgc::ground
