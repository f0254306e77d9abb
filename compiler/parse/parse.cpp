// Parse(): lex the file, cut its tokens into top-level declarations, check each for excessive
// nesting, parse each on its own (SLL first, LL with error reporting only when SLL fails), and
// build the AST. See docs/decisions/002-antlr-parse-adapter.md for why it is shaped like this.
#include "compiler/parse/parse.h"

#include <algorithm>

#include "BtgParser.h"
#include "compiler/parse/build_ast.h"
#include "compiler/parse/comments.h"
#include "compiler/parse/lex.h"
#include "compiler/parse/syntax_error.h"

namespace btgc {
namespace {

using grammar::BtgParser;
using parse::Token;

// Files beyond this are refused: the lexer holds four bytes per source byte.
constexpr std::size_t kMaxFileBytes = std::size_t{1} << 28;
// Beyond this nesting even a large stack is at risk, whatever the options say.
constexpr std::size_t kHardNestingLimit = 1000;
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

// Hands the parser the tokens of one declaration, then an EOF where the next one starts.
class DeclarationTokenSource : public antlr4::TokenSource {
 public:
  DeclarationTokenSource(const std::vector<Token>& tokens, TokenRange range, std::uint32_t eof_offset)
      : tokens_(tokens), next_(range.begin), end_(range.end), eof_offset_(eof_offset) {}

  std::unique_ptr<antlr4::Token> nextToken() override {
    if (next_ >= end_) {
      auto eof = std::make_unique<antlr4::CommonToken>(antlr4::Token::EOF);
      eof->setStartIndex(eof_offset_);
      eof->setStopIndex(eof_offset_ == 0 ? 0 : eof_offset_ - 1);
      return eof;
    }
    const Token& t = tokens_[next_++];
    auto token = std::make_unique<antlr4::CommonToken>(t.type);
    token->setStartIndex(t.begin);
    token->setStopIndex(t.end - 1);
    return token;
  }
  size_t getLine() const override { return 0; }
  size_t getCharPositionInLine() override { return 0; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return "btg"; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override {
    return antlr4::CommonTokenFactory::DEFAULT.get();
  }

 private:
  const std::vector<Token>& tokens_;
  std::size_t next_, end_;
  std::uint32_t eof_offset_;
};

}  // namespace

ast::File Parse(const SourceMap& sources, FileId file, const ParseOptions& options,
                DiagnosticSink& diagnostics) {
  const SourceFile& source = sources.file(file);
  const std::string& text = source.text();
  ast::File out;
  out.file = file;
  if (text.size() > kMaxFileBytes) {
    diagnostics.report(DiagnosticKind::FileTooLarge, Span{file, 0, 0},
                       {source.path(), std::to_string(text.size()), std::to_string(kMaxFileBytes)});
    return out;
  }

  parse::LexedFile lexed = parse::Lex(source, file, diagnostics);
  out.comments = std::move(lexed.comments);
  for (const ast::Comment& c : out.comments)
    if (auto s = parse::suppressionIn(c)) out.suppressions.push_back(std::move(*s));

  const std::vector<Token>& tokens = lexed.tokens;
  const std::size_t nesting_limit = std::min(options.max_nesting, kHardNestingLimit);
  std::size_t syntax_errors = 0;
  for (TokenRange range : splitDeclarations(tokens)) {
    if (syntax_errors >= kMaxSyntaxErrors) {
      diagnostics.report(DiagnosticKind::SyntaxError, Span{file, tokens[range.begin].begin, tokens[range.begin].end},
                         {"too many syntax errors; the rest of the file is not parsed"})
          .hint = "is this a .btg file?";
      break;
    }
    if (const Token* deep = firstTooDeep(tokens, range, nesting_limit)) {
      diagnostics.report(DiagnosticKind::NestingTooDeep, Span{file, deep->begin, deep->end},
                         {std::to_string(nesting_limit)})
          .hint = "the declaration is skipped; split the expression into smaller parts";
      ++syntax_errors;
      continue;
    }

    const std::uint32_t eof_offset = range.end < tokens.size()
        ? tokens[range.end].begin : static_cast<std::uint32_t>(text.size());
    DeclarationTokenSource token_source(tokens, range, eof_offset);
    antlr4::CommonTokenStream stream(&token_source);
    BtgParser parser(&stream);
    parser.removeErrorListeners();

    // Stage 1: SLL prediction, bail at the first problem. Almost every declaration ends here.
    parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
        antlr4::atn::PredictionMode::SLL);
    BtgParser::ChunkContext* tree = nullptr;
    std::optional<parse::SyntaxErrorReport> error;
    try {
      tree = parser.chunk();
    } catch (const antlr4::ParseCancellationException&) {
      // Stage 2: full LL, which is exact; a failure now is a real syntax error.
      parse::ChunkView view{text, tokens, range.begin, range.end, file};
      stream.seek(0);
      parser.reset();
      parser.setErrorHandler(parse::makeFirstErrorStrategy(view, error));
      parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(
          antlr4::atn::PredictionMode::LL);
      try {
        tree = parser.chunk();
      } catch (const antlr4::ParseCancellationException&) {
        tree = nullptr;
      }
    }
    if (tree != nullptr && !error) {
      parse::addDeclaration(tree, text, out, diagnostics);
      continue;
    }
    ++syntax_errors;
    if (!error) {  // not expected: the strategy records every error it bails on
      error = parse::SyntaxErrorReport{Span{file, tokens[range.begin].begin, tokens[range.begin].end},
                                       "this declaration could not be parsed", "", std::nullopt};
    }
    Diagnostic& d = diagnostics.report(DiagnosticKind::SyntaxError, error->span, {error->message});
    d.hint = error->hint;
    if (error->opened_at) d.notes.push_back({*error->opened_at, "opened here"});
  }

  parse::attachDocComments(text, out.comments, out.decls);
  return out;
}

}  // namespace btgc
