#include "compiler/parse/parse_cache.h"

#include <functional>
#include <string_view>

#include "compiler/parse/moved_copy.h"
#include "compiler/parse/parse_memory.h"

namespace btgc {

ParseCache::ParseCache() : memory_(std::make_unique<parse::ParseMemory>()) {}
ParseCache::~ParseCache() = default;
void ParseCache::dropUnused() { memory_->dropUnused(); }
ParseCache::Stats ParseCache::stats() const { return memory_->stats; }

namespace parse {

LexedFile ParseMemory::lex(const SourceFile& source, FileId file, DiagnosticSink& diagnostics) {
  auto known = lexings_.find(source.path());
  std::optional<LexedFile> lexed;
  if (known != lexings_.end()) {
    lexed = Relex(source, file, known->second.text, known->second.lexed);
    if (lexed) ++stats.relexed;
  }
  if (!lexed) lexed = Lex(source, file, diagnostics);
  if (lexed->error_offsets.empty()) {
    Lexing& memo = lexings_[source.path()];
    memo.text = source.text();
    memo.lexed = *lexed;
    memo.used = generation_;
  } else if (known != lexings_.end()) {
    known->second.used = generation_;  // an error may be fixed by the next edit: relex from here
  }
  return std::move(*lexed);
}

DeclarationText ParseMemory::declaration(const std::string& text, const std::vector<Token>& tokens,
                                         std::size_t begin, std::size_t end) const {
  DeclarationText d{text, tokens, begin, end, 0};
  const std::uint32_t first = tokens[begin].begin, last = tokens[end - 1].end;
  std::uint64_t h = std::hash<std::string_view>()(std::string_view(text).substr(first, last - first));
  for (std::size_t i = begin; i < end; ++i) {
    const Token& t = tokens[i];
    for (std::uint64_t v : {std::uint64_t{t.type}, std::uint64_t{t.begin - first}, std::uint64_t{t.end - first}})
      h = (h ^ v) * 0x100000001b3ull;  // FNV-1a steps over the token fields
  }
  d.hash = h;
  return d;
}

bool ParseMemory::same(const Declaration& known, const DeclarationText& d) const {
  const std::uint32_t first = d.tokens[d.begin].begin, last = d.tokens[d.end - 1].end;
  if (known.tokens.size() != d.end - d.begin || known.text.size() != last - first) return false;
  if (d.text.compare(first, last - first, known.text) != 0) return false;
  for (std::size_t i = 0; i < known.tokens.size(); ++i) {
    const Token &k = known.tokens[i], &t = d.tokens[d.begin + i];
    if (k.type != t.type || k.begin != t.begin - first || k.end != t.end - first ||
        k.unterminated != t.unterminated)
      return false;
  }
  return true;
}

std::optional<ast::TopLevel> ParseMemory::reuse(const DeclarationText& d, FileId file) {
  auto [from, to] = declarations_.equal_range(d.hash);
  for (auto it = from; it != to; ++it) {
    Declaration& known = it->second;
    if (!same(known, d)) continue;
    known.used = generation_;
    ++stats.declarations_reused;
    const std::int64_t delta = static_cast<std::int64_t>(d.tokens[d.begin].begin) - known.begin;
    return movedCopy(known.parsed, file, delta);
  }
  return std::nullopt;
}

void ParseMemory::remember(const DeclarationText& d, const ast::TopLevel& parsed) {
  ++stats.declarations_parsed;
  const std::uint32_t first = d.tokens[d.begin].begin, last = d.tokens[d.end - 1].end;
  const FileId file = std::visit([](const auto& decl) { return decl.span.file; }, parsed.decl);
  // Only a declaration that depends on nothing but its own bytes (no span reaching past them).
  if (!spansWithin(parsed, file, first, last)) return;
  Declaration known;
  known.text = d.text.substr(first, last - first);
  known.tokens.reserve(d.end - d.begin);
  for (std::size_t i = d.begin; i < d.end; ++i) {
    const Token& t = d.tokens[i];
    known.tokens.push_back(Token{t.type, t.begin - first, t.end - first, t.unterminated});
  }
  known.begin = first;
  known.parsed = movedCopy(parsed, file, 0);
  known.parsed.doc.reset();  // attached afterwards from the comments, which are not cached here
  known.used = generation_;
  declarations_.emplace(d.hash, std::move(known));
}

void ParseMemory::dropUnused() {
  for (auto it = lexings_.begin(); it != lexings_.end();)
    it = it->second.used < generation_ ? lexings_.erase(it) : std::next(it);
  for (auto it = declarations_.begin(); it != declarations_.end();)
    it = it->second.used < generation_ ? declarations_.erase(it) : std::next(it);
  ++generation_;
}

}  // namespace parse
}  // namespace btgc
