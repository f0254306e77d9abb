#include "compiler/parse/lex.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "BtgLexer.h"
#include "compiler/parse/utf8.h"

namespace btgc::parse {
namespace {

using grammar::BtgLexer;

// ANTLR 4.9 decodes UTF-8 into code points, which would make token indices code-point indices.
// Feeding one code unit per byte instead (bytes >= 0x80 become U+0080..U+00FF) keeps every index
// a byte offset; the grammar only ever needs to know "some non-ASCII byte" there.
class ByteInputStream : public antlr4::ANTLRInputStream {
 public:
  explicit ByteInputStream(std::u32string units) { _data = std::move(units); }
};

// Reports the first few diagnostics of a kind one by one, then one summary for the rest, so a
// binary file gives a handful of lines instead of millions.
class CappedReporter {
 public:
  CappedReporter(DiagnosticSink& sink, DiagnosticKind kind, const char* what)
      : sink_(sink), kind_(kind), what_(what) {}
  // Returns the diagnostic when one is stored (to add a hint), else nullptr.
  Diagnostic* report(Span span, std::string arg, std::size_t still_to_come) {
    ++count_;
    if (count_ <= kLexicalReportsPerKind) return &sink_.report(kind_, span, {std::move(arg)});
    if (count_ > kLexicalReportsPerKind + 1) return nullptr;
    Diagnostic& d = sink_.report(kind_, span, {std::move(arg)});
    if (still_to_come > 0)
      d.message += ", and " + std::to_string(still_to_come) + " more " + what_ +
                   " after it (not reported one by one)";
    return &d;
  }

 private:
  DiagnosticSink& sink_;
  DiagnosticKind kind_;
  const char* what_;
  std::size_t count_ = 0;
};

std::string hexByte(unsigned char byte) {
  char buffer[3];
  std::snprintf(buffer, sizeof buffer, "%02X", byte);
  return buffer;
}

std::uint32_t decodeCodePoint(const std::string& text, std::size_t at, std::size_t length) {
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[at + i]); };
  if (length == 1) return byte(0);
  std::uint32_t cp = byte(0) & (0xFF >> (length + 1));
  for (std::size_t i = 1; i < length; ++i) cp = (cp << 6) | (byte(i) & 0x3F);
  return cp;
}

// How a stray character is shown in a message: itself when visible, else its code point.
std::string displayCharacter(const std::string& text, std::size_t at, std::size_t length) {
  const std::uint32_t cp = decodeCodePoint(text, at, length);
  const bool invisible = cp <= 0x20 || (cp >= 0x7F && cp <= 0xA0) || cp == 0xAD ||
                         (cp >= 0x2000 && cp <= 0x200F) ||  // spaces, zero-width joiners, marks
                         (cp >= 0x2028 && cp <= 0x202F) || (cp >= 0x205F && cp <= 0x206F) ||
                         cp == 0xFEFF || (cp >= 0xFFF0 && cp <= 0xFFFF);
  if (!invisible) return text.substr(at, length);
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "U+%04X", static_cast<unsigned>(cp));
  return buffer;
}

const char* strayCharacterHint(std::uint32_t cp) {
  if (cp == 0x201C || cp == 0x201D) return "strings are written in straight double quotes \"...\"";
  if (cp >= 0x80) return "only ASCII may appear outside comments and strings";
  switch (cp) {
    case '#': return "comments start with // or /*";
    case '\'': return "strings are written in double quotes";
    case '&': case '!': case '~': return "negate a literal with 'not'";
    default: return "";
  }
}

// One code unit per byte (see ByteInputStream).
std::u32string codeUnits(const std::string& text) {
  std::u32string units(text.size(), U' ');
  for (std::size_t i = 0; i < text.size(); ++i) units[i] = static_cast<unsigned char>(text[i]);
  // A leading byte-order mark is an editor artefact, not a character of the program.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) units[0] = units[1] = units[2] = U' ';
  return units;
}

// How far past its end the lexer may look to end a token (`1.5e+` is read to end `1.5e`; two
// bytes), with room to spare: a token that ends this far before a change is not affected by it.
constexpr std::uint32_t kLexerLookahead = 8;

}  // namespace

LexedFile Lex(const SourceFile& source, FileId file, DiagnosticSink& diagnostics) {
  const std::string& text = source.text();
  LexedFile out;

  std::u32string units = codeUnits(text);

  std::vector<std::uint32_t> invalid = invalidUtf8Bytes(text);
  CappedReporter invalid_bytes(diagnostics, DiagnosticKind::InvalidUtf8, "invalid bytes");
  for (std::size_t i = 0; i < invalid.size(); ++i) {
    std::uint32_t at = invalid[i];
    units[at] = U' ';  // lexed as a space: one bad byte must not split or join tokens
    Diagnostic* d = invalid_bytes.report(Span{file, at, at + 1},
                                         hexByte(static_cast<unsigned char>(text[at])),
                                         invalid.size() - i - 1);
    if (d != nullptr && i == 0) d->hint = "save the file as UTF-8";
  }

  ByteInputStream input(std::move(units));
  BtgLexer lexer(&input);
  lexer.removeErrorListeners();  // every input matches some rule (ERROR_CHAR), but be safe

  // Stray characters are reported after lexing, so the summary can say how many there were.
  std::vector<Token> stray, unterminated;
  out.tokens.reserve(text.size() / 5 + 16);
  std::uint32_t continuation_end = 0;  // bytes of a multi-byte character already reported
  for (;;) {
    std::unique_ptr<antlr4::Token> t = lexer.nextToken();
    const std::size_t type = t->getType();
    if (type == antlr4::Token::EOF) break;
    Token token{static_cast<std::uint32_t>(type), static_cast<std::uint32_t>(t->getStartIndex()),
                static_cast<std::uint32_t>(t->getStopIndex() + 1)};
    const Span span{file, token.begin, token.end};
    switch (type) {
      case BtgLexer::LINE_COMMENT:
      case BtgLexer::BLOCK_COMMENT:
        out.comments.push_back({text.substr(token.begin, token.end - token.begin), span});
        break;
      case BtgLexer::UNTERMINATED_COMMENT: {
        out.comments.push_back({text.substr(token.begin, token.end - token.begin), span});
        diagnostics.report(DiagnosticKind::UnterminatedComment, Span{file, token.begin, token.begin + 2})
            .hint = "close the comment with */ (block comments do not nest)";
        out.error_offsets.push_back(token.begin);
        break;
      }
      case BtgLexer::UNTERMINATED_STRING:
        unterminated.push_back(token);
        token.type = BtgLexer::STRING;
        token.unterminated = true;
        out.tokens.push_back(token);
        break;
      case BtgLexer::ERROR_CHAR:
        if (token.begin < continuation_end) break;
        {
          std::size_t length = utf8SequenceLength(text, token.begin);
          if (length == 0) length = 1;  // cannot happen (invalid bytes became spaces); be safe
          continuation_end = token.begin + static_cast<std::uint32_t>(length);
          stray.push_back(Token{token.type, token.begin, continuation_end});
        }
        break;
      default:
        out.tokens.push_back(token);
    }
  }

  CappedReporter stray_characters(diagnostics, DiagnosticKind::InvalidCharacter,
                                  "unexpected characters");
  CappedReporter unterminated_strings(diagnostics, DiagnosticKind::UnterminatedString,
                                      "unterminated strings");
  for (std::size_t i = 0; i < unterminated.size(); ++i) {
    const Token& u = unterminated[i];
    if (Diagnostic* d = unterminated_strings.report(Span{file, u.begin, u.end}, "", unterminated.size() - i - 1))
      d->hint = "close the string with \" on the same line";
    out.error_offsets.push_back(u.begin);
  }
  out.error_offsets.insert(out.error_offsets.end(), invalid.begin(), invalid.end());
  for (const Token& s : stray) out.error_offsets.push_back(s.begin);
  std::sort(out.error_offsets.begin(), out.error_offsets.end());
  for (std::size_t i = 0; i < stray.size(); ++i) {
    const Token& s = stray[i];
    Diagnostic* d = stray_characters.report(
        Span{file, s.begin, s.end}, displayCharacter(text, s.begin, s.end - s.begin),
        stray.size() - i - 1);
    if (d != nullptr) d->hint = strayCharacterHint(decodeCodePoint(text, s.begin, s.end - s.begin));
  }
  return out;
}

std::optional<LexedFile> Relex(const SourceFile& source, FileId file, const std::string& old_text,
                               const LexedFile& old) {
  const std::string& text = source.text();
  if (!old.error_offsets.empty() || !invalidUtf8Bytes(text).empty()) return std::nullopt;

  // The change: old [prefix, old_text.size() - suffix) became new [prefix, text.size() - suffix).
  const std::size_t common = std::min(text.size(), old_text.size());
  std::size_t prefix = 0;
  while (prefix < common && text[prefix] == old_text[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < common - prefix &&
         text[text.size() - 1 - suffix] == old_text[old_text.size() - 1 - suffix])
    ++suffix;
  const std::int64_t delta = static_cast<std::int64_t>(text.size()) - static_cast<std::int64_t>(old_text.size());
  const std::uint64_t change_end = text.size() - suffix;  // in the new text

  // Lexing restarts where an old token or comment ends well before the change: the lexer starts
  // a token there in the new text too, and everything before it is as it was.
  const std::uint32_t limit = prefix > kLexerLookahead ? static_cast<std::uint32_t>(prefix) - kLexerLookahead : 0;
  auto tokens_before = std::partition_point(old.tokens.begin(), old.tokens.end(),
                                            [&](const Token& t) { return t.end <= limit; });
  auto comments_before = std::partition_point(old.comments.begin(), old.comments.end(),
                                              [&](const ast::Comment& c) { return c.span.end <= limit; });
  std::uint32_t restart = 0;
  if (tokens_before != old.tokens.begin()) restart = std::prev(tokens_before)->end;
  if (comments_before != old.comments.begin())
    restart = std::max(restart, std::prev(comments_before)->span.end);

  LexedFile out;
  out.tokens.reserve(old.tokens.size() + 16);
  out.tokens.assign(old.tokens.begin(), tokens_before);
  out.comments.reserve(old.comments.size() + 4);
  for (auto c = old.comments.begin(); c != comments_before; ++c)
    out.comments.push_back({c->text, Span{file, c->span.begin, c->span.end}});

  ByteInputStream input(codeUnits(text));
  input.seek(restart);
  BtgLexer lexer(&input);
  lexer.removeErrorListeners();
  for (;;) {
    std::unique_ptr<antlr4::Token> t = lexer.nextToken();
    const std::size_t type = t->getType();
    if (type == antlr4::Token::EOF) return out;
    const Token token{static_cast<std::uint32_t>(type), static_cast<std::uint32_t>(t->getStartIndex()),
                      static_cast<std::uint32_t>(t->getStopIndex() + 1)};
    if (token.begin >= change_end) {
      // Past the change, where an old token or comment began: the lexer, which has no state
      // between tokens, reads the same bytes from here as before, so the rest is the old rest.
      const std::uint32_t old_begin = static_cast<std::uint32_t>(token.begin - delta);
      auto rest_tokens = std::partition_point(old.tokens.begin(), old.tokens.end(),
                                              [&](const Token& o) { return o.begin < old_begin; });
      auto rest_comments = std::partition_point(old.comments.begin(), old.comments.end(),
                                                [&](const ast::Comment& c) { return c.span.begin < old_begin; });
      if ((rest_tokens != old.tokens.end() && rest_tokens->begin == old_begin) ||
          (rest_comments != old.comments.end() && rest_comments->span.begin == old_begin)) {
        auto moved = [&](std::uint32_t offset) { return static_cast<std::uint32_t>(offset + delta); };
        for (auto o = rest_tokens; o != old.tokens.end(); ++o)
          out.tokens.push_back(Token{o->type, moved(o->begin), moved(o->end), o->unterminated});
        for (auto c = rest_comments; c != old.comments.end(); ++c)
          out.comments.push_back({c->text, Span{file, moved(c->span.begin), moved(c->span.end)}});
        return out;
      }
    }
    switch (type) {
      case BtgLexer::LINE_COMMENT:
      case BtgLexer::BLOCK_COMMENT:
        out.comments.push_back({text.substr(token.begin, token.end - token.begin), Span{file, token.begin, token.end}});
        break;
      case BtgLexer::UNTERMINATED_COMMENT:
      case BtgLexer::UNTERMINATED_STRING:
      case BtgLexer::ERROR_CHAR:
        return std::nullopt;  // Lex() reports it, with the file's other lexical errors
      default:
        out.tokens.push_back(token);
    }
  }
}

}  // namespace btgc::parse
