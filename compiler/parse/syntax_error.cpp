#include "compiler/parse/syntax_error.h"

#include <algorithm>
#include <cstring>
#include <set>

#include "BtgParser.h"

namespace btgc::parse {
namespace {

using grammar::BtgParser;
using antlr4::ParserRuleContext;
using TokenSet = std::set<std::size_t>;

constexpr std::size_t kEof = antlr4::Token::EOF;

std::string clip(std::string_view text) {
  constexpr std::size_t kMax = 32;
  if (text.size() <= kMax) return std::string(text);
  return std::string(text.substr(0, kMax)) + "...";
}

std::string_view tokenText(const ChunkView& c, const Token& t) {
  return std::string_view(c.text).substr(t.begin, t.end - t.begin);
}

std::string text(const ChunkView& c, antlr4::Token* t) {
  std::size_t begin = t->getStartIndex(), end = t->getStopIndex() + 1;
  return end > begin && end <= c.text.size() ? c.text.substr(begin, end - begin) : std::string();
}

bool isName(std::size_t type) {
  return type == BtgParser::ID || type == BtgParser::ROBOT || type == BtgParser::FIXTURE ||
         type == BtgParser::OBJECT;
}

std::string describeFound(const ChunkView& c, std::size_t global_index) {
  if (global_index >= c.tokens.size()) return "the end of the file";
  const Token& t = c.tokens[global_index];
  if (t.type == BtgParser::STRING) return "a string";
  return "'" + clip(tokenText(c, t)) + "'";
}

// The text of the first `name` child of a rule context: the name of a declaration, a parameter,
// the predicate of a literal, the callee of a call. Empty when not parsed yet.
std::string firstName(const ChunkView& c, ParserRuleContext* ctx) {
  for (antlr4::tree::ParseTree* child : ctx->children) {
    if (auto* name = dynamic_cast<BtgParser::NameContext*>(child)) {
      antlr4::Token* start = name->getStart();
      if (start == nullptr || !isName(start->getType())) return {};
      std::size_t begin = start->getStartIndex(), end = start->getStopIndex() + 1;
      return clip(std::string_view(c.text).substr(begin, end - begin));
    }
  }
  return {};
}

std::string named(const std::string& kind, const std::string& name) {
  return name.empty() ? kind : kind + " '" + name + "'";
}

bool hasChildToken(ParserRuleContext* ctx, std::size_t type) {
  for (antlr4::tree::ParseTree* child : ctx->children)
    if (auto* terminal = dynamic_cast<antlr4::tree::TerminalNode*>(child))
      if (terminal->getSymbol()->getType() == type) return true;
  return false;
}

const char* declKind(std::size_t rule) {
  switch (rule) {
    case BtgParser::RuleTypeDecl: return "type";
    case BtgParser::RuleSenseDecl: return "sense";
    case BtgParser::RulePrimitiveDecl: return "primitive";
    case BtgParser::RulePredicateDecl: return "predicate";
    case BtgParser::RuleActionDecl: return "action";
    case BtgParser::RulePolicyDecl: return "policy";
    case BtgParser::RuleSceneDecl: return "scene";
    case BtgParser::RuleTaskSetDecl: return "tasks";
    default: return nullptr;
  }
}

// "action 'Pick'": the declaration around ctx (a task counts), named when its name is parsed.
std::string describeDecl(const ChunkView& c, ParserRuleContext* ctx) {
  for (; ctx != nullptr; ctx = dynamic_cast<ParserRuleContext*>(ctx->parent)) {
    std::size_t rule = ctx->getRuleIndex();
    if (rule == BtgParser::RuleTaskDecl) return named("task", firstName(c, ctx));
    if (rule == BtgParser::RuleDomainDecl) return "the domain declaration";
    if (rule == BtgParser::RuleImportDecl) return "the import";
    if (const char* kind = declKind(rule)) return named(kind, firstName(c, ctx));
  }
  return {};
}

// The innermost construct around ctx worth naming: "the pre: list of action 'Pick'",
// "the goal of task 'easy'", "the arguments of 'reach'".
std::string describeConstruct(const ChunkView& c, ParserRuleContext* ctx) {
  auto parent = [](ParserRuleContext* x) { return dynamic_cast<ParserRuleContext*>(x->parent); };
  auto in = [&](ParserRuleContext* x) {
    std::string decl = describeDecl(c, x);
    return decl.empty() ? std::string() : " of " + decl;
  };
  for (; ctx != nullptr; ctx = parent(ctx)) {
    switch (ctx->getRuleIndex()) {
      case BtgParser::RuleParams:
      case BtgParser::RuleParam:
        return "the parameters" + in(ctx);
      case BtgParser::RuleSenseBinding:
        return "the sense binding" + in(ctx);
      case BtgParser::RuleClause: {
        if (auto* lits = dynamic_cast<BtgParser::LiteralClauseContext*>(ctx))
          return "the " + (lits->kind ? text(c, lits->kind) : std::string("pre")) + ": list" + in(ctx);
        if (dynamic_cast<BtgParser::PolicyClauseContext*>(ctx)) return "the policy: list" + in(ctx);
        return "the cost: clause" + in(ctx);
      }
      case BtgParser::RuleLiteral: {
        std::string predicate = firstName(c, ctx);
        if (!predicate.empty() && hasChildToken(ctx, BtgParser::LPAREN))
          return "the arguments of '" + predicate + "'";
        continue;
      }
      case BtgParser::RuleCallArgs: {
        ParserRuleContext* owner = parent(ctx);
        std::string callee = owner ? firstName(c, owner) : std::string();
        return callee.empty() ? std::string("the arguments of a call") : "the arguments of '" + callee + "'";
      }
      case BtgParser::RuleCall:
      case BtgParser::RulePolicyItem: {
        auto* item = dynamic_cast<BtgParser::PolicyItemContext*>(ctx);
        if (item != nullptr && item->call() == nullptr) continue;  // a hyperparameter
        ParserRuleContext* call = item != nullptr ? item->call() : ctx;
        std::string decl = describeDecl(c, ctx);
        return "the call to '" + firstName(c, call) + "'" + (decl.empty() ? "" : " in " + decl);
      }
      case BtgParser::RuleHyperParam:
      case BtgParser::RuleHyperDomain: {
        ParserRuleContext* param = ctx->getRuleIndex() == BtgParser::RuleHyperParam ? ctx : parent(ctx);
        return named("parameter", param ? firstName(c, param) : "") + in(ctx);
      }
      case BtgParser::RuleSceneItem: {
        auto* item = static_cast<BtgParser::SceneItemContext*>(ctx);
        std::string kind = item->kind ? text(c, item->kind) : std::string("scene item");
        return named(kind, firstName(c, ctx)) + in(ctx);
      }
      case BtgParser::RuleSceneProp: {
        std::string key = firstName(c, ctx);
        if (dynamic_cast<BtgParser::KeypointPropContext*>(ctx)) key = "keypoint";
        auto* item = dynamic_cast<BtgParser::SceneItemContext*>(parent(ctx));
        if (item == nullptr || item->kind == nullptr) return named("property", key);
        return named("property", key) + " of " + named(text(c, item->kind), firstName(c, item));
      }
      case BtgParser::RuleObjectsClause:
        return "the objects clause" + in(ctx);
      case BtgParser::RuleInitClause:
        return "the init: list" + in(ctx);
      case BtgParser::RuleTaskDecl: {
        std::string task = named("task", firstName(c, ctx));
        return hasChildToken(ctx, BtgParser::GOAL) ? "the goal of " + task : task;
      }
      case BtgParser::RuleChunk:
      case BtgParser::RuleTopDecl:
        return {};
      default:
        if (declKind(ctx->getRuleIndex()) || ctx->getRuleIndex() == BtgParser::RuleDomainDecl ||
            ctx->getRuleIndex() == BtgParser::RuleImportDecl)
          return describeDecl(c, ctx);
        continue;  // name, expr, term, policyItem, ...: described by what holds them
    }
  }
  return {};
}

bool removeAll(TokenSet& set, std::initializer_list<std::size_t> types) {
  bool any = false;
  for (std::size_t t : types) any |= set.erase(t) > 0;
  return any;
}

void eraseNames(TokenSet& set) {
  removeAll(set, {BtgParser::ID, BtgParser::ROBOT, BtgParser::FIXTURE, BtgParser::OBJECT});
}

std::string joinAlternatives(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += i + 1 == parts.size() ? " or " : ", ";
    out += parts[i];
  }
  return out;
}

// "a literal such as On(x, s), '?' or ';'": groups of tokens said as what they start.
std::string describeExpected(TokenSet set, ParserRuleContext* ctx, const antlr4::dfa::Vocabulary& vocabulary) {
  std::vector<std::string> parts;
  const std::size_t rule = ctx ? ctx->getRuleIndex() : std::size_t{BtgParser::RuleChunk};
  if (set.count(kEof) || set.count(BtgParser::ACTION) || set.count(BtgParser::TYPE)) {
    removeAll(set, {kEof, BtgParser::DOMAIN, BtgParser::IMPORT, BtgParser::TYPE, BtgParser::SENSE,
                    BtgParser::PRIMITIVE, BtgParser::PREDICATE, BtgParser::ACTION,
                    BtgParser::POLICY, BtgParser::SCENE, BtgParser::TASKS});
    parts.push_back("a declaration (type, sense, primitive, predicate, action, policy, scene or tasks)");
  }
  if (removeAll(set, {BtgParser::PRE, BtgParser::ADD, BtgParser::DEL, BtgParser::COST})) {
    set.erase(BtgParser::POLICY);
    parts.push_back("a clause (pre:, add:, del:, policy: or cost:)");
  }
  if (removeAll(set, {BtgParser::OBJECTS, BtgParser::INIT, BtgParser::TASK}))
    parts.push_back("'objects', 'init:' or 'task'");
  if (rule == BtgParser::RuleSceneDecl && set.count(BtgParser::ROBOT)) {
    eraseNames(set);
    parts.push_back("a scene item (robot, fixture or object)");
  }
  if (set.count(BtgParser::KEYPOINT)) {
    removeAll(set, {BtgParser::KEYPOINT});
    eraseNames(set);
    parts.push_back("a property such as mass 0.1kg");
  }
  if (set.count(BtgParser::NUMBER) && set.count(BtgParser::QUANTITY)) {
    removeAll(set, {BtgParser::NUMBER, BtgParser::QUANTITY, BtgParser::MINUS, BtgParser::LPAREN,
                    BtgParser::STRING});
    eraseNames(set);
    parts.push_back("an expression");
  }
  if (set.count(BtgParser::NOT) ||
      (set.count(BtgParser::ID) && (rule == BtgParser::RuleLiteralList || rule == BtgParser::RuleInitClause ||
                                    rule == BtgParser::RuleTaskDecl))) {
    removeAll(set, {BtgParser::NOT});
    eraseNames(set);
    parts.push_back("a literal such as On(x, s)");
  }
  if (set.count(BtgParser::PARAM)) {
    removeAll(set, {BtgParser::PARAM});
    eraseNames(set);
    parts.push_back("a 'param' declaration or a primitive call such as open(r)");
  }
  if (set.count(BtgParser::ID)) {
    eraseNames(set);
    parts.push_back(set.erase(BtgParser::WILDCARD) ? "a name or '_'" : "a name");
  }
  if (set.erase(BtgParser::STRING)) parts.push_back("a string such as \"std/manipulation.btg\"");
  if (set.erase(BtgParser::NUMBER)) parts.push_back("a number");
  for (std::size_t t : set) {
    std::string literal = vocabulary.getLiteralName(t);
    parts.push_back(literal.empty() ? vocabulary.getDisplayName(t) : literal);
  }
  return joinAlternatives(parts);
}

bool onlyClosers(const TokenSet& set) {
  for (std::size_t t : set)
    if (t != BtgParser::SEMI && t != BtgParser::RPAREN && t != BtgParser::RBRACE &&
        t != BtgParser::RBRACK && t != BtgParser::COMMA && t != BtgParser::PIPE)
      return false;
  return !set.empty();
}

// Tokens after which "expected X after 'tok'" reads well: keywords and the separators that
// announce what follows (not brackets: "in the parameters of action 'A'" says more).
bool introducesSomething(std::size_t type) {
  if (type >= BtgParser::DOMAIN && type <= BtgParser::GOAL) return !isName(type);
  return type == BtgParser::COLON || type == BtgParser::COMMA || type == BtgParser::ARROW ||
         type == BtgParser::EQUALS || type == BtgParser::PIPE || type == BtgParser::DOT ||
         type == BtgParser::MINUS;
}

bool newlineBetween(const std::string& text, std::uint32_t begin, std::uint32_t end) {
  return end > begin && std::memchr(text.data() + begin, '\n', end - begin) != nullptr;
}

// The innermost bracket of the kind `close` still open before token `upto` (global index).
std::optional<Span> openBracket(const ChunkView& c, std::size_t upto, std::size_t close) {
  std::size_t open = close == BtgParser::RBRACE ? BtgParser::LBRACE
                   : close == BtgParser::RPAREN ? BtgParser::LPAREN : BtgParser::LBRACK;
  std::vector<std::size_t> stack;
  for (std::size_t i = c.begin; i < upto && i < c.tokens.size(); ++i) {
    if (c.tokens[i].type == open) stack.push_back(i);
    else if (c.tokens[i].type == close && !stack.empty()) stack.pop_back();
  }
  if (stack.empty()) return std::nullopt;
  const Token& t = c.tokens[stack.back()];
  return Span{c.file, t.begin, t.end};
}

// The last character of text[begin, end), whole even when it takes several bytes.
Span lastCharacter(const std::string& text, FileId file, std::uint32_t begin, std::uint32_t end) {
  std::uint32_t first = end - 1;
  while (first > begin && (static_cast<unsigned char>(text[first]) & 0xC0) == 0x80) --first;
  return Span{file, first, end};
}

class FirstErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  FirstErrorStrategy(const ChunkView& chunk, std::optional<SyntaxErrorReport>& out)
      : chunk_(chunk), out_(out) {}

  void reportError(antlr4::Parser* parser, const antlr4::RecognitionException& e) override {
    record(parser, e.getOffendingToken(), e.getExpectedTokens(),
           dynamic_cast<ParserRuleContext*>(e.getCtx()));
  }
  void recover(antlr4::Parser*, std::exception_ptr) override {
    throw antlr4::ParseCancellationException();
  }
  antlr4::Token* recoverInline(antlr4::Parser* parser) override {
    record(parser, parser->getCurrentToken(), parser->getExpectedTokens(), parser->getContext());
    throw antlr4::ParseCancellationException();
  }
  // Like DefaultErrorStrategy::sync (catch a wrong token where a loop or optional part starts,
  // so the expected set is the full one), but never deletes tokens to carry on.
  void sync(antlr4::Parser* parser) override {
    antlr4::atn::ATNState* state = parser->getATN().states[parser->getState()];
    switch (state->getStateType()) {
      case antlr4::atn::ATNState::BLOCK_START:
      case antlr4::atn::ATNState::STAR_BLOCK_START:
      case antlr4::atn::ATNState::PLUS_BLOCK_START:
      case antlr4::atn::ATNState::STAR_LOOP_ENTRY:
      case antlr4::atn::ATNState::PLUS_LOOP_BACK:
      case antlr4::atn::ATNState::STAR_LOOP_BACK:
        break;
      default:
        return;
    }
    antlr4::misc::IntervalSet expected = parser->getExpectedTokens();
    if (expected.contains(parser->getTokenStream()->LA(1))) return;
    record(parser, parser->getCurrentToken(), expected, parser->getContext());
    throw antlr4::ParseCancellationException();
  }

 private:
  void record(antlr4::Parser* parser, antlr4::Token* offending,
              const antlr4::misc::IntervalSet& expected_set, ParserRuleContext* ctx) {
    if (out_) return;
    const ChunkView& c = chunk_;
    TokenSet expected;
    for (ssize_t t : expected_set.toList()) expected.insert(static_cast<std::size_t>(t));
    expected.erase(antlr4::Token::EPSILON);

    // The offending token as a file-wide index; the declaration's EOF is the next one's start.
    std::size_t local = offending ? offending->getTokenIndex() : 0;
    std::size_t found = std::min(c.begin + local, c.end);
    const bool found_is_end = found >= c.end;
    const Token* previous = found > c.begin ? &c.tokens[found - 1] : nullptr;
    const bool next_line = previous != nullptr &&
        (found >= c.tokens.size() || newlineBetween(c.text, previous->end, c.tokens[found].begin));

    // A statement rarely continues on the next line: when ';' would do, that is what is missing.
    if (next_line && expected.count(BtgParser::SEMI)) expected = {BtgParser::SEMI};

    SyntaxErrorReport report;
    const std::string what = describeExpected(expected, ctx, parser->getVocabulary());
    const std::string construct = describeConstruct(c, ctx);
    const std::string decl = describeDecl(c, ctx);
    std::string where;
    if (expected == TokenSet{BtgParser::SEMI}) {
      if (!construct.empty()) where = " after " + construct;
    } else if (previous != nullptr && introducesSomething(previous->type)) {
      where = " after '" + clip(tokenText(c, *previous)) + "'";
      if (!decl.empty() && decl.find('\'') != std::string::npos) where += " in " + decl;
    } else if (!construct.empty()) {
      where = " in " + construct;
    }

    const bool at_previous = previous != nullptr && (next_line || found_is_end) && onlyClosers(expected);
    report.message = "expected " + what + where;
    if (at_previous) {
      report.span = lastCharacter(c.text, c.file, previous->begin, previous->end);
    } else {
      report.message += ", found " + describeFound(c, found);
      report.span = found < c.tokens.size()
                        ? Span{c.file, c.tokens[found].begin, c.tokens[found].end}
                        : endOfFileSpan(c.text, c.file);
    }
    // When the declaration ran out, say which bracket is still open.
    for (std::size_t closer : {BtgParser::RBRACE, BtgParser::RPAREN, BtgParser::RBRACK})
      if (found_is_end && expected.count(closer) && !report.opened_at)
        report.opened_at = openBracket(c, found, closer);
    const std::size_t found_type = found < c.end ? c.tokens[found].type : kEof;
    if (expected.count(BtgParser::ID) && found_type >= BtgParser::DOMAIN &&
        found_type <= BtgParser::GOAL && !isName(found_type))
      report.hint = "'" + clip(tokenText(c, c.tokens[found])) + "' is a keyword and cannot be a name";
    if (found_type == BtgParser::RBRACE && expected.count(kEof))
      report.hint = "this '}' closes nothing; is there one too many?";
    if (ctx && ctx->getRuleIndex() == BtgParser::RuleParam && expected.count(BtgParser::COLON))
      report.hint = "parameters are written name: type, e.g. x: block";
    if (ctx && ctx->getRuleIndex() == BtgParser::RuleLiteral && expected.count(BtgParser::LPAREN))
      report.hint = "a literal is a predicate applied to arguments, e.g. On(x, s)";
    out_ = std::move(report);
  }

  const ChunkView chunk_;
  std::optional<SyntaxErrorReport>& out_;
};

}  // namespace

std::shared_ptr<antlr4::ANTLRErrorStrategy> makeFirstErrorStrategy(
    const ChunkView& chunk, std::optional<SyntaxErrorReport>& out) {
  return std::make_shared<FirstErrorStrategy>(chunk, out);
}

Span endOfFileSpan(const std::string& text, FileId file) {
  std::size_t end = text.size();
  while (end > 0 && (text[end - 1] == ' ' || text[end - 1] == '\t' || text[end - 1] == '\n' ||
                     text[end - 1] == '\r' || text[end - 1] == '\f'))
    --end;
  if (end == 0) return Span{file, 0, 0};
  return lastCharacter(text, file, 0, static_cast<std::uint32_t>(end));
}

}  // namespace btgc::parse
