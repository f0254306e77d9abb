// The two ways fmt reports a change: editor edits (FormattingEdits) and a unified diff for
// people (UnifiedDiff).
#include <algorithm>
#include <sstream>

#include "compiler/fmt/fmt.h"
#include "compiler/parse/lex.h"

namespace btgc::fmt {
namespace {

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// One line of an edit script: kept (' '), removed ('-') or added ('+').
struct DiffLine {
  char op;
  std::string_view text;
  std::size_t old_line;  // 0-based position in `before` where this line is or would be
  std::size_t new_line;
};

// A longest-common-subsequence edit script of the lines between the common prefix and suffix.
// Formatting changes few lines, so the middle is small; past a size limit it is one replacement.
std::vector<DiffLine> editScript(const std::vector<std::string_view>& a,
                                 const std::vector<std::string_view>& b) {
  std::size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix])
    ++suffix;
  const std::size_t n = a.size() - prefix - suffix, m = b.size() - prefix - suffix;

  std::vector<DiffLine> script;
  for (std::size_t i = 0; i < prefix; ++i) script.push_back({' ', a[i], i, i});
  if (n * m <= 4'000'000) {
    std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);
    auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return lcs[i * (m + 1) + j]; };
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = m; j-- > 0;)
        at(i, j) = a[prefix + i] == b[prefix + j] ? at(i + 1, j + 1) + 1
                                                  : std::max(at(i + 1, j), at(i, j + 1));
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[prefix + i] == b[prefix + j]) {
        script.push_back({' ', a[prefix + i], prefix + i, prefix + j});
        ++i, ++j;
      } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
        script.push_back({'-', a[prefix + i], prefix + i, prefix + j});
        ++i;
      } else {
        script.push_back({'+', b[prefix + j], prefix + i, prefix + j});
        ++j;
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) script.push_back({'-', a[prefix + i], prefix + i, prefix});
    for (std::size_t j = 0; j < m; ++j)
      script.push_back({'+', b[prefix + j], prefix + n, prefix + j});
  }
  for (std::size_t k = 0; k < suffix; ++k)
    script.push_back({' ', a[prefix + n + k], prefix + n + k, prefix + m + k});
  return script;
}

parse::LexedFile lexQuietly(std::string_view text) {
  SourceFile source("<text>", std::string(text));
  DiagnosticSink ignored;
  return parse::Lex(source, 0, ignored);
}

}  // namespace

std::vector<TextEdit> FormattingEdits(std::string_view original, std::string_view formatted) {
  if (original == formatted) return {};
  const std::vector<parse::Token> before = lexQuietly(original).tokens;
  const std::vector<parse::Token> after = lexQuietly(formatted).tokens;
  const auto whole = [&] {
    return std::vector<TextEdit>{
        {0, static_cast<std::uint32_t>(original.size()), std::string(formatted)}};
  };
  if (before.size() != after.size()) return whole();  // not Format(original): replace it all
  std::vector<TextEdit> edits;
  // Gap k is the text before token k (gap before.size() is the text after the last token).
  for (std::size_t k = 0; k <= before.size(); ++k) {
    std::uint32_t old_begin = k == 0 ? 0 : before[k - 1].end;
    std::uint32_t old_end = k == before.size() ? original.size() : before[k].begin;
    std::uint32_t new_begin = k == 0 ? 0 : after[k - 1].end;
    std::uint32_t new_end = k == after.size() ? formatted.size() : after[k].begin;
    if (k < before.size() &&
        original.substr(before[k].begin, before[k].end - before[k].begin) !=
            formatted.substr(after[k].begin, after[k].end - after[k].begin))
      return whole();
    std::string_view old_gap = original.substr(old_begin, old_end - old_begin);
    std::string_view new_gap = formatted.substr(new_begin, new_end - new_begin);
    if (old_gap != new_gap) edits.push_back({old_begin, old_end, std::string(new_gap)});
  }
  return edits;
}

std::string UnifiedDiff(std::string_view before, std::string_view after, const std::string& path) {
  if (before == after) return "";
  const std::vector<DiffLine> script = editScript(splitLines(before), splitLines(after));
  constexpr std::size_t kContext = 3;
  std::ostringstream out;
  out << "--- a/" << path << "\n+++ b/" << path << "\n";
  std::size_t k = 0;
  while (k < script.size()) {
    while (k < script.size() && script[k].op == ' ') ++k;
    if (k == script.size()) break;
    // A hunk: from kContext lines before this change to kContext lines after the last change
    // that is at most 2*kContext kept lines away from the previous one.
    std::size_t begin = k >= kContext ? k - kContext : 0;
    std::size_t end = k;
    while (end < script.size()) {
      if (script[end].op != ' ') {
        ++end;
        continue;
      }
      std::size_t run = end;
      while (run < script.size() && script[run].op == ' ') ++run;
      if (run == script.size() || run - end > 2 * kContext) {
        end = std::min(run, end + kContext);
        break;
      }
      end = run;
    }
    std::size_t old_count = 0, new_count = 0;
    for (std::size_t i = begin; i < end; ++i) {
      if (script[i].op != '+') ++old_count;
      if (script[i].op != '-') ++new_count;
    }
    out << "@@ -" << script[begin].old_line + (old_count ? 1 : 0) << "," << old_count << " +"
        << script[begin].new_line + (new_count ? 1 : 0) << "," << new_count << " @@\n";
    for (std::size_t i = begin; i < end; ++i) out << script[i].op << script[i].text << "\n";
    k = end;
  }
  return out.str();
}

}  // namespace btgc::fmt
