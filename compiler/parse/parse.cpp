// Parse(): lex the file, cut its tokens into top-level declarations, check each for excessive
// nesting, parse each on its own (SLL first, LL with error reporting only when SLL fails), and
// build the AST. See docs/decisions/002-antlr-parse-adapter.md for why it is shaped like this.
#include "compiler/parse/parse.h"

#include <algorithm>

#include "BtgParser.h"
#include "compiler/parse/build_ast.h"
#include "compiler/parse/comments.h"
#include "compiler/parse/lex.h"
#include "compiler/parse/parse_memory.h"
#include "compiler/parse/syntax_error.h"

namespace btgc {
namespace {

using grammar::BtgParser;
using parse::Token;

// Files beyond this are refused: the lexer holds four bytes per source byte.
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 28;
// Beyond this nesting even a large stack is at risk, whatever the options say.
constexpr std::size_t kHardNestingLimit = 1000;
// ANTLR's parse tree costs a few hundred bytes per token while a declaration is parsed; beyond
// this a declaration (in practice: generated garbage) is refused rather than risking the memory.
constexpr std::size_t kMaxDeclarationTokens = std::size_t{1} << 20;
// After this many syntax errors the rest of the file is most likely not .btg at all.
constexpr std::size_t kMaxSyntaxErrors = 100;

bool isName(std::size_t type) {
  return type == BtgParser::ID || type == BtgParser::ROBOT || type == BtgParser::FIXTURE ||
         type == BtgParser::OBJECT;
}

// Does token i begin a top-level declaration? The keywords that only ever start one always do
// (so a missing '}' costs one declaration, not the rest of the file); `sense` and `policy` also
// appear inside declarations and are told apart by their neighbours.
bool startsDeclaration(const std::vector<Token>& tokens, std::size_t i, std::size_t brace_depth) {
  auto type = [&](std::size_t k) { return k < tokens.size() ? tokens[k].type : antlr4::Token::EOF; };
  switch (tokens[i].type) {
    case BtgParser::DOMAIN: case BtgParser::IMPORT: case BtgParser::TYPE:
    case BtgParser::PRIMITIVE: case BtgParser::PREDICATE: case BtgParser::ACTION:
    case BtgParser::SCENE: case BtgParser::TASKS:
      return true;
    case BtgParser::SENSE:  // `predicate On(...) sense resting_on(...)` binds, after a ')'
      return i == 0 || tokens[i - 1].type != BtgParser::RPAREN;
    case BtgParser::POLICY:  // `policy: a | b;` is a clause of an action
      if (type(i + 1) == BtgParser::COLON) return false;
      return brace_depth == 0 || (isName(type(i + 1)) && type(i + 2) == BtgParser::LPAREN);
    default:
      return false;
  }
}

struct TokenRange {
  std::size_t begin, end;
};

std::vector<TokenRange> splitDeclarations(const std::vector<Token>& tokens) {
  std::vector<TokenRange> chunks;
  std::size_t depth = 0;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i == 0 || startsDeclaration(tokens, i, depth)) {
      if (!chunks.empty()) chunks.back().end = i;
      chunks.push_back({i, tokens.size()});
      depth = 0;
    }
    if (tokens[i].type == BtgParser::LBRACE) ++depth;
    if (tokens[i].type == BtgParser::RBRACE && depth > 0) --depth;
  }
  return chunks;
}

// The first token nested deeper than `limit` (brackets of any kind, and runs of unary '-',
// which recurse without brackets), or nullptr.
const Token* firstTooDeep(const std::vector<Token>& tokens, TokenRange range, std::size_t limit) {
  std::size_t depth = 0, minus_run = 0;
  for (std::size_t i = range.begin; i < range.end; ++i) {
    const std::size_t type = tokens[i].type;
    if (type == BtgParser::LPAREN || type == BtgParser::LBRACE || type == BtgParser::LBRACK) ++depth;
    if ((type == BtgParser::RPAREN || type == BtgParser::RBRACE || type == BtgParser::RBRACK) && depth > 0)
      --depth;
    minus_run = type == BtgParser::MINUS ? minus_run + 1 : 0;
    if (depth + minus_run > limit) return &tokens[i];
  }
  return nullptr;
}

// A token as small as ANTLR allows (CommonToken is four times bigger): a file of 10 MB can hold
// millions of tokens, and the parser keeps every token of a declaration alive while it parses.
class CompactToken : public antlr4::WritableToken {
 public:
  CompactToken(const std::string& text, std::size_t type, std::uint32_t begin, std::uint32_t end)
      : text_(&text), begin_(begin), end_(end), type_(static_cast<std::uint32_t>(type)) {}

  std::string getText() const override {
    return type_ == kEofType ? std::string("<EOF>") : text_->substr(begin_, end_ - begin_);
  }
  size_t getType() const override { return type_ == kEofType ? antlr4::Token::EOF : type_; }
  size_t getLine() const override { return 0; }
  size_t getCharPositionInLine() const override { return 0; }
  size_t getChannel() const override { return antlr4::Token::DEFAULT_CHANNEL; }
  size_t getTokenIndex() const override { return index_; }
  size_t getStartIndex() const override { return begin_; }
  size_t getStopIndex() const override { return end_ == 0 ? 0 : end_ - 1; }
  antlr4::TokenSource* getTokenSource() const override { return nullptr; }
  antlr4::CharStream* getInputStream() const override { return nullptr; }
  std::string toString() const override { return getText(); }

  void setText(const std::string&) override {}
  void setType(size_t type) override { type_ = static_cast<std::uint32_t>(type); }
  void setLine(size_t) override {}
  void setCharPositionInLine(size_t) override {}
  void setChannel(size_t) override {}
  void setTokenIndex(size_t index) override { index_ = static_cast<std::uint32_t>(index); }

 private:
  static constexpr std::uint32_t kEofType = ~std::uint32_t{0};
  const std::string* text_;
  std::uint32_t begin_, end_;
  std::uint32_t type_;
  std::uint32_t index_ = 0;
};

// Hands the parser the tokens of one declaration, then an EOF where the next one starts.
class DeclarationTokenSource : public antlr4::TokenSource {
 public:
  DeclarationTokenSource(const std::string& text, const std::vector<Token>& tokens)
      : text_(text), tokens_(tokens) {}
  void select(TokenRange range, std::uint32_t eof_offset) {
    next_ = range.begin;
    end_ = range.end;
    eof_offset_ = eof_offset;
  }

  std::unique_ptr<antlr4::Token> nextToken() override {
    if (next_ >= end_)  // an empty EOF token where the next declaration starts
      return std::make_unique<CompactToken>(text_, antlr4::Token::EOF, eof_offset_, eof_offset_);
    const Token& t = tokens_[next_++];
    return std::make_unique<CompactToken>(text_, t.type, t.begin, t.end);
  }
  size_t getLine() const override { return 0; }
  size_t getCharPositionInLine() override { return 0; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return "btg"; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override {
    return antlr4::CommonTokenFactory::DEFAULT.get();
  }

 private:
  const std::string& text_;
  const std::vector<Token>& tokens_;
  std::size_t next_ = 0, end_ = 0;
  std::uint32_t eof_offset_ = 0;
};

// One parser for the whole file, pointed at one declaration after the other (constructing one
// per declaration costs more than parsing it).
class DeclarationParser {
 public:
  DeclarationParser(const std::string& text, const std::vector<Token>& tokens, FileId file)
      : text_(text), tokens_(tokens), file_(file), source_(text, tokens), stream_(&source_),
        parser_(&stream_) {
    parser_.removeErrorListeners();
  }

  // Where the declaration [range) ends: where the next one starts, or the end of the file.
  std::uint32_t endOffset(TokenRange range) const {
    return range.end < tokens_.size() ? tokens_[range.end].begin
                                      : static_cast<std::uint32_t>(text_.size());
  }

  // Parses tokens [range) as one declaration. On success returns the tree (valid until the next
  // call); on failure returns nullptr and fills `error`.
  BtgParser::ChunkContext* parse(TokenRange range, std::optional<parse::SyntaxErrorReport>& error) {
    source_.select(range, endOffset(range));
    stream_.setTokenSource(&source_);
    parser_.setTokenStream(&stream_);
    // Stage 1: SLL prediction, bail at the first problem. Almost every declaration ends here.
    parser_.setErrorHandler(bail_);
    interpreter()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
    try {
      return parser_.chunk();
    } catch (const antlr4::ParseCancellationException&) {
    }
    // Stage 2: full LL, which is exact: a failure now is a real syntax error, and the strategy
    // describes the first one.
    parse::ChunkView view{text_, tokens_, range.begin, range.end, file_};
    parser_.setTokenStream(&stream_);  // resets the parser, but does not rewind the stream:
    stream_.seek(0);
    parser_.setErrorHandler(parse::makeFirstErrorStrategy(view, error));
    interpreter()->setPredictionMode(antlr4::atn::PredictionMode::LL);
    BtgParser::ChunkContext* tree = nullptr;
    try {
      tree = parser_.chunk();
    } catch (const antlr4::ParseCancellationException&) {
      tree = nullptr;
    }
    parser_.setErrorHandler(bail_);  // the strategy refers to this call's `error`
    if (tree != nullptr && !error) return tree;
    if (!error) {  // not expected: the strategy records every error it bails on
      const Token& first = tokens_[range.begin];
      error = parse::SyntaxErrorReport{Span{file_, first.begin, first.end},
                                       "this declaration could not be parsed", "", std::nullopt};
    }
    return nullptr;
  }

 private:
  antlr4::atn::ParserATNSimulator* interpreter() {
    return parser_.getInterpreter<antlr4::atn::ParserATNSimulator>();
  }

  const std::string& text_;
  const std::vector<Token>& tokens_;
  FileId file_;
  DeclarationTokenSource source_;
  antlr4::CommonTokenStream stream_;
  BtgParser parser_;
  std::shared_ptr<antlr4::ANTLRErrorStrategy> bail_ = std::make_shared<antlr4::BailErrorStrategy>();
};

bool hasLexicalError(const std::vector<std::uint32_t>& offsets, std::uint32_t begin, std::uint32_t end) {
  auto it = std::lower_bound(offsets.begin(), offsets.end(), begin);
  return it != offsets.end() && *it < end;
}

}  // namespace

ast::File Parse(const SourceMap& sources, FileId file, const ParseOptions& options,
                DiagnosticSink& diagnostics) {
  const SourceFile& source = sources.file(file);
  const std::string& text = source.text();
  ast::File out;
  out.file = file;
  if (text.size() > kMaxFileBytes) {
    diagnostics.report(DiagnosticKind::FileTooLarge, Span{file, 0, 1},
                       {source.path(), std::to_string(text.size()), std::to_string(kMaxFileBytes)});
    return out;
  }

  parse::ParseMemory* memory = options.cache ? &options.cache->memory() : nullptr;
  parse::LexedFile lexed = memory ? memory->lex(source, file, diagnostics)
                                  : parse::Lex(source, file, diagnostics);
  out.comments = std::move(lexed.comments);
  for (const ast::Comment& c : out.comments)
    if (auto s = parse::suppressionIn(c)) out.suppressions.push_back(std::move(*s));

  const std::vector<Token>& tokens = lexed.tokens;
  const std::size_t nesting_limit = std::min(options.max_nesting, kHardNestingLimit);
  std::size_t syntax_errors = 0;
  std::optional<DeclarationParser> parser;  // made for the first declaration not reused
  const std::vector<TokenRange> declarations = splitDeclarations(tokens);
  out.decls.reserve(declarations.size());
  for (TokenRange range : declarations) {
    const Token& first = tokens[range.begin];
    if (syntax_errors >= kMaxSyntaxErrors) {
      diagnostics.report(DiagnosticKind::SyntaxError, Span{file, first.begin, first.end},
                         {"too many syntax errors; the rest of the file is not parsed"})
          .hint = "is this a .btg file?";
      break;
    }
    if (range.end - range.begin > kMaxDeclarationTokens) {
      diagnostics.report(DiagnosticKind::SyntaxError, Span{file, first.begin, first.end},
                         {"this declaration is too large to parse: " +
                          std::to_string(range.end - range.begin) + " tokens, the limit is " +
                          std::to_string(kMaxDeclarationTokens)})
          .hint = "split it into smaller declarations";
      ++syntax_errors;
      continue;
    }
    if (const Token* deep = firstTooDeep(tokens, range, nesting_limit)) {
      diagnostics.report(DiagnosticKind::NestingTooDeep, Span{file, deep->begin, deep->end},
                         {std::to_string(nesting_limit)})
          .hint = "the declaration is skipped; split the expression into smaller parts";
      ++syntax_errors;
      continue;
    }
    std::optional<parse::DeclarationText> seen;
    if (memory) {
      seen.emplace(memory->declaration(text, tokens, range.begin, range.end));
      if (std::optional<ast::TopLevel> decl = memory->reuse(*seen, file)) {
        out.decls.push_back(std::move(*decl));
        continue;
      }
    }
    if (!parser) parser.emplace(text, tokens, file);
    std::optional<parse::SyntaxErrorReport> error;
    if (BtgParser::ChunkContext* tree = parser->parse(range, error)) {
      const std::size_t diagnostics_before = diagnostics.diagnostics().size();
      const std::size_t decls_before = out.decls.size(), imports_before = out.imports.size();
      const bool had_domain = out.domain.has_value();
      parse::addDeclaration(tree, text, out, diagnostics);
      // Remembered: a declaration that parsed without a word (domain and imports are cheap and
      // depend on what came before them: a second domain is an error).
      if (memory && diagnostics.diagnostics().size() == diagnostics_before &&
          out.decls.size() == decls_before + 1 && out.imports.size() == imports_before &&
          out.domain.has_value() == had_domain)
        memory->remember(*seen, out.decls.back());
      continue;
    }
    // A stray character or an unterminated string in or just before the declaration was
    // reported already and is the likely cause: one error is enough.
    const std::uint32_t begin = range.begin == 0 ? 0 : tokens[range.begin - 1].end;
    if (hasLexicalError(lexed.error_offsets, begin, parser->endOffset(range))) continue;
    ++syntax_errors;
    Diagnostic& d = diagnostics.report(DiagnosticKind::SyntaxError, error->span, {error->message});
    d.hint = error->hint;
    if (error->opened_at) d.notes.push_back({*error->opened_at, "opened here"});
  }

  parse::attachDocComments(text, out.comments, out.decls);
  return out;
}

}  // namespace btgc
