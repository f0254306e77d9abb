#include "compiler/parse/comments.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace btgc::parse {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (isBlank(s.front()) || s.front() == '\n')) s.remove_prefix(1);
  while (!s.empty() && (isBlank(s.back()) || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

Span declSpan(const ast::Decl& decl) {
  return std::visit([](const auto& d) { return d.span; }, decl);
}

// True when only blanks precede `offset` on its line.
bool startsLine(const std::string& text, std::uint32_t offset) {
  while (offset > 0 && isBlank(text[offset - 1])) --offset;
  return offset == 0 || text[offset - 1] == '\n';
}

}  // namespace

std::optional<ast::Suppression> suppressionIn(const ast::Comment& comment) {
  static constexpr std::string_view kMarker = "btg-allow(";
  std::string_view text = comment.text;
  std::size_t at = text.find(kMarker);
  if (at == std::string_view::npos) return std::nullopt;
  std::size_t close = text.find(')', at);
  if (close == std::string_view::npos) return std::nullopt;
  std::string_view list = text.substr(at + kMarker.size(), close - at - kMarker.size());
  ast::Suppression s;
  s.span = comment.span;
  while (!list.empty()) {
    std::size_t comma = list.find(',');
    std::string_view code = trim(list.substr(0, comma));
    if (!code.empty()) s.codes.emplace_back(code);
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  if (s.codes.empty()) return std::nullopt;
  return s;
}

std::string commentBody(const std::string& comment) {
  std::string_view body = comment;
  if (body.substr(0, 2) == "//") {
    body.remove_prefix(2);
    if (!body.empty() && body.front() == ' ') body.remove_prefix(1);
    while (!body.empty() && (body.back() == '\r' || isBlank(body.back()))) body.remove_suffix(1);
    return std::string(body);
  }
  body.remove_prefix(std::min<std::size_t>(2, body.size()));         // "/*"
  if (body.size() >= 2 && body.substr(body.size() - 2) == "*/") body.remove_suffix(2);
  std::string out;
  while (true) {
    std::size_t newline = body.find('\n');
    std::string_view line = trim(body.substr(0, newline));
    if (!line.empty() && line.front() == '*') {  // the " * " of a boxed comment
      line.remove_prefix(1);
      line = trim(line);
    }
    if (!out.empty() || !line.empty()) out += std::string(line) + "\n";
    if (newline == std::string_view::npos) break;
    body.remove_prefix(newline + 1);
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

void attachDocComments(const std::string& text, const std::vector<ast::Comment>& comments,
                       std::vector<ast::TopLevel>& decls) {
  for (ast::TopLevel& top : decls) {
    std::uint32_t cursor = declSpan(top.decl).begin;
    if (cursor > text.size()) continue;
    // Comments ending at or before the declaration, nearest last.
    auto it = std::upper_bound(comments.begin(), comments.end(), cursor,
                               [](std::uint32_t offset, const ast::Comment& c) { return offset < c.span.end; });
    std::vector<const ast::Comment*> block;
    while (it != comments.begin()) {
      const ast::Comment& c = *(it - 1);
      // Only blanks and at most one line break between the comment and what follows it.
      std::uint32_t newlines = 0;
      bool only_space = true;
      for (std::uint32_t i = c.span.end; i < cursor; ++i) {
        if (text[i] == '\n') ++newlines;
        else if (!isBlank(text[i])) { only_space = false; break; }
      }
      if (!only_space || newlines > 1 || !startsLine(text, c.span.begin)) break;
      if (c.text.compare(0, 2, "//") == 0 && newlines == 0) break;  // cannot happen; be safe
      block.push_back(&c);
      cursor = c.span.begin;
      --it;
    }
    if (block.empty()) continue;
    std::reverse(block.begin(), block.end());
    ast::DocComment doc;
    doc.span = Span::cover(block.front()->span, block.back()->span);
    for (const ast::Comment* c : block) {
      if (suppressionIn(*c)) continue;  // a btg-allow comment is not documentation
      if (!doc.text.empty()) doc.text += '\n';
      doc.text += commentBody(c->text);
    }
    if (!doc.text.empty()) top.doc = std::move(doc);
  }
}

}  // namespace btgc::parse
