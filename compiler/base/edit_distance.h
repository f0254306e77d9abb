// "Did you mean" support: the closest candidate to a misspelled name.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btgc {

// Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
// two adjacent characters ("Hodling" -> "Holding" is one edit), each substring edited once.
// Case-sensitive.
std::size_t editDistance(std::string_view a, std::string_view b);

// The same when it is at most `limit`; otherwise some value greater than `limit`, found early:
// only the band of width 2 * limit + 1 around the diagonal is computed, and the computation
// stops at the first row whose every entry exceeds the limit.
std::size_t editDistanceAtMost(std::string_view a, std::string_view b, std::size_t limit);

// The candidate closest to `name` if it is close enough to be a plausible typo
// (distance <= max(1, len/3); a difference in case only counts as 0); ties go to the first
// candidate. Candidates whose length rules them out cost one comparison.
std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace btgc
