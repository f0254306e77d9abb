#include "compiler/fmt/fmt.h"

#include <algorithm>

#include "compiler/parse/lex.h"
#include "compiler/parse/parse.h"

namespace btgc::fmt {
namespace {

using parse::Token;

// Where a trailing comment starts; the last pass replaces it by the padding that aligns the
// trailing comments of consecutive lines (as in stdlib/std/dual_arm.btg).
constexpr char kTrailingCommentMark = '\x01';

bool isWordStart(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}

// What a statement is, for the few rules that depend on it.
enum class StatementKind { Other, Type, Predicate, Task, LiteralClause, SceneItem };

// Lays out one file. The layout depends only on the tokens, the comments and where the author
// put blank lines and line breaks in literal lists, never on other whitespace: that is what
// makes formatting idempotent.
class Printer {
 public:
  Printer(std::string_view text, const parse::LexedFile& lexed, const FormatOptions& options)
      : text_(text), tokens_(lexed.tokens), comments_(lexed.comments), options_(options) {
    markSetBraces();
  }

  std::string print() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) printToken(i);
    flushComments(text_.size());
    if (!out_.empty()) {
      trimTrailingSpaces();
      out_ += '\n';
    }
    return alignTrailingComments(out_);
  }

 private:
  // ---------- tokens

  std::string_view tokenText(std::size_t i) const {
    return text_.substr(tokens_[i].begin, tokens_[i].end - tokens_[i].begin);
  }
  bool is(std::size_t i, std::string_view s) const { return i < tokens_.size() && tokenText(i) == s; }
  bool isWord(std::size_t i) const { return isWordStart(text_[tokens_[i].begin]); }
  bool isBlockOpen(std::size_t i) const { return is(i, "{") && !set_brace_[i]; }
  bool isBlockClose(std::size_t i) const { return is(i, "}") && !set_brace_[i]; }
  bool opensNest(std::size_t i) const { return is(i, "(") || is(i, "[") || (is(i, "{") && set_brace_[i]); }
  bool closesNest(std::size_t i) const { return is(i, ")") || is(i, "]") || (is(i, "}") && set_brace_[i]); }

  // `in {0deg, 90deg}` is a set of choices, every other brace a block.
  void markSetBraces() {
    set_brace_.assign(tokens_.size(), false);
    std::vector<bool> open;
    for (std::size_t i = 0; i < tokens_.size(); ++i) {
      if (is(i, "{")) {
        set_brace_[i] = i > 0 && is(i - 1, "in");
        open.push_back(set_brace_[i]);
      } else if (is(i, "}")) {
        set_brace_[i] = !open.empty() && open.back();
        if (!open.empty()) open.pop_back();
      }
    }
  }

  StatementKind kindOf(std::size_t first) const {
    if (is(first, "type")) return StatementKind::Type;
    if (is(first, "predicate")) return StatementKind::Predicate;
    if (is(first, "task")) return StatementKind::Task;
    if ((is(first, "pre") || is(first, "add") || is(first, "del") || is(first, "init")) &&
        is(first + 1, ":"))
      return StatementKind::LiteralClause;
    if ((is(first, "robot") || is(first, "fixture") || is(first, "object")) && is(first + 2, ":"))
      return StatementKind::SceneItem;
    return StatementKind::Other;
  }

  // The last token of the statement starting at `first`: its `;`, or the `{` opening its block.
  std::size_t statementEnd(std::size_t first) const {
    int nest = 0;
    for (std::size_t j = first; j < tokens_.size(); ++j) {
      if (opensNest(j)) ++nest;
      if (closesNest(j)) --nest;
      if (nest <= 0 && (is(j, ";") || isBlockOpen(j))) return j;
      if (isBlockClose(j)) return j == first ? j : j - 1;
    }
    return tokens_.size() - 1;
  }

  // Whether one space separates tokens `p` and `c` (else none), when no line break does.
  // `nest` counts the brackets open before `c` in its statement.
  bool spaceBetween(std::size_t p, std::size_t c, StatementKind kind, int nest) const {
    if (is(c, ";")) return is(p, ":");  // `del: ;`
    if (is(c, ",") || is(c, ")") || is(c, "]") || is(c, ".")) return false;
    if (is(p, "(") || is(p, "[") || is(p, ".") || is(p, "-")) return false;
    if (is(p, "{") && set_brace_[p]) return false;
    if (is(c, "}") && set_brace_[c]) return false;
    if (is(c, ":")) return kind == StatementKind::Type;  // `type block : movable;`
    if (is(c, "(")) {
      // A scene item's properties take tuples (`color (0.5, 0.4, 0.2)`); its shape is a call.
      if (kind == StatementKind::SceneItem && nest == 0) return !(p > 0 && is(p - 1, "="));
      return !isWord(p) || is(p, "at") || is(p, "in");  // calls: `On(x)`
    }
    return true;
  }

  // The width of tokens [from, to] laid out on one line.
  std::size_t widthOf(std::size_t from, std::size_t to, StatementKind kind) const {
    std::size_t width = 0;
    int nest = 0;
    for (std::size_t j = from; j <= to && j < tokens_.size(); ++j) {
      if (j > from && spaceBetween(j - 1, j, kind, nest)) ++width;
      width += tokens_[j].end - tokens_[j].begin;
      if (opensNest(j)) ++nest;
      if (closesNest(j)) --nest;
    }
    return width;
  }

  // ---------- comments and source whitespace

  bool hasCommentIn(std::uint32_t begin, std::uint32_t end) const {
    auto it = std::lower_bound(comments_.begin(), comments_.end(), begin,
                               [](const ast::Comment& c, std::uint32_t at) { return c.span.begin < at; });
    return it != comments_.end() && it->span.begin < end;
  }
  std::size_t newlinesIn(std::uint32_t begin, std::uint32_t end) const {
    if (end <= begin) return 0;
    return static_cast<std::size_t>(std::count(text_.begin() + begin, text_.begin() + end, '\n'));
  }

  // ---------- alignment runs

  // The token before which a statement is padded to align with its neighbours: `sense` of a
  // predicate, `goal` of a task; tokens_.size() when the statement does not align.
  std::size_t alignedToken(std::size_t first, std::size_t end) const {
    StatementKind kind = kindOf(first);
    if (hasCommentIn(tokens_[first].begin, tokens_[end].end)) return tokens_.size();
    for (std::size_t j = first + 1; j <= end; ++j) {
      if (kind == StatementKind::Predicate && is(j, "sense")) return j;
      if (kind == StatementKind::Task && is(j, "goal")) return j;
    }
    return tokens_.size();
  }

  // Called at the start of an aligned statement that is not in the current run: the run is the
  // statements of the same kind that follow with no blank line or comment between them.
  void startRun(std::size_t first) {
    StatementKind kind = kindOf(first);
    run_width_ = 0;
    std::size_t j = first;
    while (true) {
      std::size_t end = statementEnd(j);
      std::size_t aligned = alignedToken(j, end);
      if (kindOf(j) != kind || aligned == tokens_.size()) break;
      run_width_ = std::max(run_width_, widthOf(j, aligned - 1, kind));
      run_end_ = end + 1;
      std::size_t next = end + 1;
      if (next >= tokens_.size() || hasCommentIn(tokens_[end].end, tokens_[next].begin) ||
          newlinesIn(tokens_[end].end, tokens_[next].begin) >= 2)
        break;
      j = next;
    }
  }

  // ---------- output

  std::size_t column() const {
    if (line_pending_) return pending_indent_;
    std::size_t last = out_.rfind('\n');
    return last == std::string::npos ? out_.size() : out_.size() - last - 1;
  }
  void emit(std::string_view s) {
    if (line_pending_) {
      out_.append(pending_indent_, ' ');
      line_pending_ = false;
    }
    out_ += s;
  }
  void trimTrailingSpaces() {
    while (!out_.empty() && out_.back() == ' ') out_.pop_back();
  }
  void newline(std::size_t indent, bool blank) {
    trimTrailingSpaces();
    out_ += '\n';
    if (blank) out_ += '\n';
    line_pending_ = true;
    pending_indent_ = indent;
  }
  std::size_t blockIndent() const { return depth_ * options_.indent; }
  std::size_t continuationIndent() const {
    return list_column_ ? *list_column_ : blockIndent() + 2 * options_.indent;
  }

  // Comments that start before `offset`, placed where they were: after the code of their line
  // (trailing) or on lines of their own.
  void flushComments(std::size_t offset) {
    while (next_comment_ < comments_.size() && comments_[next_comment_].span.begin < offset) {
      const ast::Comment& comment = comments_[next_comment_++];
      std::string_view body = text_.substr(comment.span.begin, comment.span.end - comment.span.begin);
      while (!body.empty() && (body.back() == ' ' || body.back() == '\t' || body.back() == '\r'))
        body.remove_suffix(1);
      const bool line_comment = body.substr(0, 2) == "//";
      const std::size_t newlines_before = newlinesIn(last_end_, comment.span.begin);
      const bool ends_line = comment.span.end >= text_.size() ||
                             newlinesIn(comment.span.end, nextItemBegin()) > 0;
      if (!out_.empty() && newlines_before == 0) {
        if (in_statement_ && !line_comment && !ends_line) {  // f(a, /* b */ c)
          if (!line_pending_) out_ += ' ';
          emit(body);
          out_ += ' ';
          inline_comment_ = true;
        } else {
          trimTrailingSpaces();
          out_ += kTrailingCommentMark;
          out_ += body;
          break_pending_ = true;
        }
      } else {
        if (!out_.empty()) {
          bool blank = !in_statement_ && newlines_before >= 2 && !just_opened_;
          newline(in_statement_ ? continuationIndent() : blockIndent(), blank);
        }
        emit(body);
        break_pending_ = true;
        just_opened_ = false;
      }
      last_end_ = comment.span.end;
    }
  }
  std::uint32_t nextItemBegin() const {
    std::uint32_t next = static_cast<std::uint32_t>(text_.size());
    if (next_comment_ < comments_.size()) next = comments_[next_comment_].span.begin;
    if (next_token_ < tokens_.size()) next = std::min(next, tokens_[next_token_].begin);
    return next;
  }

  void printToken(std::size_t i) {
    next_token_ = i;
    flushComments(tokens_[i].begin);
    next_token_ = i + 1;
    if (!in_statement_) {
      if (isBlockClose(i) && depth_ > 0) --depth_;
      if (!out_.empty()) {
        bool blank = newlinesIn(last_end_, tokens_[i].begin) >= 2 && !just_opened_ &&
                     !isBlockClose(i);
        newline(blockIndent(), blank);
      }
      just_opened_ = false;
      break_pending_ = false;
      if (isBlockClose(i)) {
        emit("}");
        last_end_ = tokens_[i].end;
        return;
      }
      startStatement(i);
    } else {
      separate(i);
    }
    if (list_starts_next_) {
      list_column_ = column();
      list_starts_next_ = false;
    }
    emit(tokenText(i));
    last_end_ = tokens_[i].end;
    afterToken(i);
  }

  void startStatement(std::size_t i) {
    in_statement_ = true;
    first_ = i;
    kind_ = kindOf(i);
    nest_ = 0;
    list_column_.reset();
    list_starts_next_ = false;
    aligned_token_ = tokens_.size();
    if (kind_ == StatementKind::Predicate || kind_ == StatementKind::Task) {
      std::size_t aligned = alignedToken(i, statementEnd(i));
      if (aligned != tokens_.size()) {
        if (i >= run_end_) startRun(i);
        aligned_token_ = aligned;
        aligned_pad_ = run_width_ - widthOf(i, aligned - 1, kind_) + 1;
      }
    }
  }

  // The whitespace before token `i` inside a statement.
  void separate(std::size_t i) {
    if (break_pending_) {
      newline(continuationIndent(), false);
      break_pending_ = false;
      inline_comment_ = false;
      return;
    }
    if (inline_comment_) {
      inline_comment_ = false;
      return;
    }
    if (i == aligned_token_) {
      out_.append(aligned_pad_, ' ');
      return;
    }
    if (list_column_ && nest_ == 0 && is(i - 1, ",")) {
      bool author_break = newlinesIn(tokens_[i - 1].end, tokens_[i].begin) > 0;
      std::size_t element_end = i;
      for (int nest = 0; element_end + 1 < tokens_.size(); ++element_end) {
        if (opensNest(element_end)) ++nest;
        if (closesNest(element_end)) --nest;
        if (nest == 0 && (is(element_end + 1, ",") || is(element_end + 1, ";"))) {
          ++element_end;
          break;
        }
      }
      if (author_break || column() + 1 + widthOf(i, element_end, kind_) > options_.max_width) {
        newline(*list_column_, false);
        return;
      }
    }
    if (spaceBetween(i - 1, i, kind_, nest_)) out_ += ' ';
  }

  void afterToken(std::size_t i) {
    if (opensNest(i)) ++nest_;
    if (closesNest(i)) --nest_;
    if (nest_ <= 0 && is(i, ";")) {
      in_statement_ = false;
    } else if (nest_ <= 0 && isBlockOpen(i)) {
      in_statement_ = false;
      ++depth_;
      just_opened_ = true;
    }
    if ((kind_ == StatementKind::LiteralClause && i == first_ + 1) ||
        (kind_ == StatementKind::Task && is(i, "goal")))
      list_starts_next_ = !is(i + 1, ";");
  }

  // Pads the trailing comments of consecutive lines to one column, two spaces after the
  // longest code among them.
  static std::string alignTrailingComments(const std::string& text) {
    std::vector<std::string> lines;
    for (std::size_t start = 0; start < text.size();) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      lines.push_back(text.substr(start, end - start));
      start = end + 1;
    }
    std::string out;
    for (std::size_t i = 0; i < lines.size();) {
      std::size_t j = i;
      std::size_t width = 0;
      while (j < lines.size() && lines[j].find(kTrailingCommentMark) != std::string::npos) {
        width = std::max(width, lines[j].find(kTrailingCommentMark));
        ++j;
      }
      if (j == i) {
        out += lines[i++];
        out += '\n';
        continue;
      }
      for (; i < j; ++i) {
        std::size_t mark = lines[i].find(kTrailingCommentMark);
        std::string code = lines[i].substr(0, mark);
        out += code;
        out.append(width - mark + 2, ' ');
        out += lines[i].substr(mark + 1);
        out += '\n';
      }
    }
    if (!text.empty() && text.back() != '\n' && !out.empty()) out.pop_back();
    return out;
  }

  std::string_view text_;
  const std::vector<Token>& tokens_;
  const std::vector<ast::Comment>& comments_;
  const FormatOptions& options_;
  std::vector<bool> set_brace_;

  std::string out_;
  bool line_pending_ = false;    // a newline was written; the indent comes with the next text
  std::size_t pending_indent_ = 0;
  std::size_t depth_ = 0;        // block nesting
  std::uint32_t last_end_ = 0;   // source offset after the last token or comment printed
  std::size_t next_comment_ = 0;
  std::size_t next_token_ = 0;
  bool just_opened_ = false;     // no blank line right after `{`
  bool break_pending_ = false;   // a comment ended the line: the next token starts a new one
  bool inline_comment_ = false;  // an inline /* */ already put a space before the next token

  bool in_statement_ = false;
  std::size_t first_ = 0;
  StatementKind kind_ = StatementKind::Other;
  int nest_ = 0;                 // (, [ and set braces open in the statement
  std::optional<std::size_t> list_column_;  // where a literal list's lines start
  bool list_starts_next_ = false;
  std::size_t aligned_token_ = 0;
  std::size_t aligned_pad_ = 1;
  std::size_t run_end_ = 0;      // first token after the current alignment run
  std::size_t run_width_ = 0;
};

}  // namespace

std::optional<std::string> Format(const SourceMap& sources, FileId file,
                                  const FormatOptions& options, DiagnosticSink& diagnostics) {
  const std::size_t errors_before = diagnostics.errorCount();
  Parse(sources, file, ParseOptions{}, diagnostics);
  if (diagnostics.errorCount() > errors_before) return std::nullopt;
  DiagnosticSink lex_diagnostics;  // the same as Parse() just reported: none
  const SourceFile& source = sources.file(file);
  parse::LexedFile lexed = parse::Lex(source, file, lex_diagnostics);
  return Printer(source.text(), lexed, options).print();
}

std::optional<std::string> Format(std::string_view text, const FormatOptions& options) {
  SourceMap sources;
  FileId file = sources.add("<text>", std::string(text));
  DiagnosticSink diagnostics;
  return Format(sources, file, options, diagnostics);
}

}  // namespace btgc::fmt
