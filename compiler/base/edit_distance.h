// "Did you mean" support: the closest candidate to a misspelled name.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace btgc {

std::size_t editDistance(std::string_view a, std::string_view b);  // Levenshtein, case-sensitive

// The candidate closest to `name` if it is close enough to be a plausible typo
// (distance <= max(1, len/3)); ties go to the first candidate.
std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace btgc
