#include "compiler/base/edit_distance.h"

#include <algorithm>
#include <cctype>
#include <limits>

namespace btgc {

std::size_t editDistance(std::string_view a, std::string_view b) {
  return editDistanceAtMost(a, b, std::max(a.size(), b.size()));
}

std::size_t editDistanceAtMost(std::string_view a, std::string_view b, std::size_t limit) {
  const std::size_t n = a.size(), m = b.size();
  if ((n > m ? n - m : m - n) > limit) return limit + 1;
  // Three rows of the OSA table (the transposition looks two rows back); cells outside the band
  // |i - j| <= limit are "more than limit".
  const std::size_t over = limit + 1;
  // Names are short: the rows live on the stack unless the second string is long.
  constexpr std::size_t kOnStack = 64;
  std::size_t stack_rows[3][kOnStack];
  std::vector<std::size_t> heap_rows;
  std::size_t *before = stack_rows[0], *previous = stack_rows[1], *row = stack_rows[2];
  if (m + 1 > kOnStack) {
    heap_rows.resize(3 * (m + 1));
    before = heap_rows.data();
    previous = before + (m + 1);
    row = previous + (m + 1);
  }
  std::fill(before, before + m + 1, over);
  std::fill(previous, previous + m + 1, over);
  for (std::size_t j = 0; j <= std::min(m, limit); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    std::size_t lo = i > limit ? i - limit : 0, hi = std::min(m, i + limit);
    std::fill(row, row + m + 1, over);
    if (lo == 0) row[0] = i;
    std::size_t best = lo == 0 ? row[0] : over;
    for (std::size_t j = std::max<std::size_t>(lo, 1); j <= hi; ++j) {
      std::size_t d = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      d = std::min({d, previous[j] + 1, row[j - 1] + 1});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d = std::min(d, before[j - 2] + 1);
      row[j] = std::min(d, over);
      best = std::min(best, row[j]);
    }
    if (best > limit) return over;
    std::swap(before, previous);
    std::swap(previous, row);
  }
  return std::min(previous[m], over);
}

std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates) {
  const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  const std::string* best = nullptr;
  std::size_t best_distance = limit + 1;
  for (const auto& c : candidates) {
    // A candidate can beat the best only if its length is within best_distance - 1 of the name's.
    std::size_t gap = c.size() > name.size() ? c.size() - name.size() : name.size() - c.size();
    if (gap >= best_distance || c == name) continue;
    // A difference in case only is the most plausible typo of all.
    bool case_only = gap == 0 &&
                     std::equal(c.begin(), c.end(), name.begin(), [](char x, char y) {
                       return std::tolower(static_cast<unsigned char>(x)) ==
                              std::tolower(static_cast<unsigned char>(y));
                     });
    std::size_t d = case_only ? 0 : editDistanceAtMost(name, c, best_distance - 1);
    if (d < best_distance) {
      best_distance = d;
      best = &c;
      if (d == 0) break;  // nothing beats a case-only difference, and ties go to the first
    }
  }
  if (!best) return std::nullopt;
  return *best;
}

}  // namespace btgc
