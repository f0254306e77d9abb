#include "tests/runner/golden_file.h"

#include <algorithm>
#include <regex>
#include <sstream>

namespace btgc::golden {
namespace {

constexpr const char* kStdoutPrefix = "// CHECK:STDOUT:";
constexpr const char* kStderrPrefix = "// CHECK:STDERR:";
constexpr const char* kArgsPrefix = "// ARGS:";
constexpr const char* kAutoupdate = "// AUTOUPDATE";

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string trimLeft(const std::string& s) {
  std::size_t i = s.find_first_not_of(" \t");
  return i == std::string::npos ? "" : s.substr(i);
}

std::string expectationText(const std::string& line, const char* prefix) {
  std::string rest = trimLeft(line).substr(std::string(prefix).size());
  if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
  return rest;
}

std::string checkLine(Stream stream, const std::string& text) {
  std::string prefix = stream == Stream::Stdout ? kStdoutPrefix : kStderrPrefix;
  return text.empty() ? prefix : prefix + " " + text;
}

// A line that starts a diagnostic: `path:line:col: error[...]` or `path: warning[...]` (no
// location). Notes and source lines continue the block of the diagnostic before them.
bool startsDiagnostic(const std::string& line) {
  static const std::regex start(R"(^\S[^ ]*: (error|warning)(\[[A-Z][0-9]+\])?: )");
  return std::regex_search(line, start);
}

}  // namespace

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}

std::optional<Stream> GoldenFile::checkLineStream(const std::string& line) {
  std::string trimmed = trimLeft(line);
  if (startsWith(trimmed, kStdoutPrefix)) return Stream::Stdout;
  if (startsWith(trimmed, kStderrPrefix)) return Stream::Stderr;
  return std::nullopt;
}

GoldenFile GoldenFile::parse(const std::string& text) {
  GoldenFile file;
  file.lines = splitLines(text);
  file.trailing_newline = text.empty() || text.back() == '\n';
  file.args = {"check", "%s"};
  for (const std::string& line : file.lines) {
    std::string trimmed = trimLeft(line);
    if (startsWith(trimmed, kArgsPrefix)) {
      std::istringstream words(trimmed.substr(std::string(kArgsPrefix).size()));
      file.args.clear();
      for (std::string word; words >> word;) file.args.push_back(word);
    }
    if (trimmed == kAutoupdate) ++file.autoupdate_markers;
  }
  return file;
}

std::string GoldenFile::text() const {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    out += lines[i];
    if (i + 1 < lines.size() || trailing_newline) out += '\n';
  }
  return out;
}

std::vector<std::string> GoldenFile::expected(Stream stream) const {
  static const std::regex relative(R"(\[\[@LINE([+-][0-9]+)?\]\])");
  std::vector<std::string> result;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (checkLineStream(lines[i]) != stream) continue;
    std::string text = expectationText(lines[i], stream == Stream::Stdout ? kStdoutPrefix
                                                                          : kStderrPrefix);
    std::string expanded;
    auto begin = std::sregex_iterator(text.begin(), text.end(), relative);
    std::size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
      long offset = (*it)[1].matched ? std::stol((*it)[1].str()) : 0;
      expanded += text.substr(last, it->position() - last);
      expanded += std::to_string(static_cast<long>(i) + 1 + offset);
      last = it->position() + it->length();
    }
    result.push_back(expanded + text.substr(last));
  }
  return result;
}

std::string normalizeOutput(std::string text,
                            const std::vector<std::pair<std::string, std::string>>& replacements) {
  for (const auto& [from, to] : replacements) {
    if (from.empty()) continue;
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return text;
}

std::string regenerate(const GoldenFile& file, const std::vector<std::string>& stdout_lines,
                       const std::vector<std::string>& stderr_lines,
                       const std::string& file_name) {
  // The input without its old expectations; old line number -> index among the input lines.
  std::vector<std::string> input;
  std::vector<std::size_t> input_index_of_line;  // for each old line, the next input line
  for (const std::string& line : file.lines) {
    input_index_of_line.push_back(input.size());
    if (!GoldenFile::checkLineStream(line)) input.push_back(line);
  }
  const std::size_t old_line_count = file.lines.size();
  const std::size_t end = input.size();  // "after the last input line"

  // Where an old line number points among the input lines: an index, or past the end (the
  // end-of-file position) with how far past it.
  struct Target {
    std::size_t index;
    std::size_t past_end;
  };
  auto targetOf = [&](std::size_t old_line) -> Target {
    if (old_line >= 1 && old_line <= old_line_count) return {input_index_of_line[old_line - 1], 0};
    return {end, old_line - old_line_count};
  };

  // Lines that name this file with a line number get a relative reference.
  const std::regex reference("(^|[^A-Za-z0-9_./-])" + std::regex_replace(
      file_name, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") + ":([0-9]+):");

  // Split stderr into diagnostic blocks and place each above its primary line, keeping the
  // output order (a block never goes above the one printed before it).
  struct Block {
    std::vector<std::string> lines;
    std::size_t at = 0;
  };
  std::vector<Block> blocks;
  for (const std::string& line : stderr_lines) {
    if (blocks.empty() || startsDiagnostic(line)) blocks.push_back({});
    blocks.back().lines.push_back(line);
  }
  // Output that names no line of this file goes below the `// ARGS` and `// AUTOUPDATE` header.
  std::size_t floor = 0;
  for (std::size_t i = 0; i < input.size(); ++i)
    if (trimLeft(input[i]) == kAutoupdate) floor = i + 1;
  for (Block& block : blocks) {
    std::smatch m;
    std::size_t at = floor;
    if (std::regex_search(block.lines.front(), m, reference) && m.position(0) == 0)
      at = std::max(floor, targetOf(std::stoul(m[2].str())).index);
    block.at = floor = at;
  }

  // Lay the new file out, remembering each input line's new line number (1-based).
  struct Pending {
    std::size_t new_line;
    const std::string* text;
  };
  std::vector<std::string> out_lines;
  std::vector<Pending> stderr_checks;
  std::vector<std::size_t> new_line_of_input(end + 1);
  std::size_t next_block = 0;
  for (std::size_t i = 0; i <= end; ++i) {
    for (; next_block < blocks.size() && blocks[next_block].at == i; ++next_block)
      for (const std::string& line : blocks[next_block].lines) {
        out_lines.emplace_back();  // filled below, once every line number is known
        stderr_checks.push_back({out_lines.size(), &line});
      }
    new_line_of_input[i] = out_lines.size() + 1;
    if (i < end) out_lines.push_back(input[i]);
  }
  for (const std::string& line : stdout_lines) out_lines.push_back(checkLine(Stream::Stdout, line));
  const std::size_t new_line_count = out_lines.size();

  for (const Pending& check : stderr_checks) {
    std::string text;
    std::size_t last = 0;
    const std::string& line = *check.text;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), reference);
         it != std::sregex_iterator(); ++it) {
      const std::smatch& m = *it;
      Target target = targetOf(std::stoul(m[2].str()));
      std::size_t new_line = target.index < end ? new_line_of_input[target.index]
                                                : new_line_count + target.past_end;
      long offset = static_cast<long>(new_line) - static_cast<long>(check.new_line);
      std::string ref = offset == 0 ? "[[@LINE]]"
                        : offset > 0 ? "[[@LINE+" + std::to_string(offset) + "]]"
                                     : "[[@LINE" + std::to_string(offset) + "]]";
      text += line.substr(last, m.position(0) - last) + m[1].str() + file_name + ":" + ref + ":";
      last = m.position(0) + m.length(0);
    }
    out_lines[check.new_line - 1] = checkLine(Stream::Stderr, text + line.substr(last));
  }

  GoldenFile regenerated = file;
  regenerated.lines = std::move(out_lines);
  regenerated.trailing_newline = true;
  return regenerated.text();
}

std::string diffLines(const std::vector<std::string>& expected,
                      const std::vector<std::string>& actual) {
  if (expected == actual) return "";
  // Longest common subsequence; outputs are small (hundreds of lines at most).
  const std::size_t n = expected.size(), m = actual.size();
  std::vector<std::vector<std::size_t>> lcs(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      lcs[i][j] = expected[i] == actual[j] ? lcs[i + 1][j + 1] + 1
                                           : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  std::string diff;
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    if (i < n && j < m && expected[i] == actual[j]) {
      diff += "  " + expected[i] + "\n";
      ++i, ++j;
    } else if (i < n && (j == m || lcs[i + 1][j] >= lcs[i][j + 1])) {
      diff += "- " + expected[i++] + "\n";
    } else {
      diff += "+ " + actual[j++] + "\n";
    }
  }
  return diff;
}

}  // namespace btgc::golden
