// ParseCache: parsing with a cache after edits gives exactly what parsing without one gives, over
// every .btg file of the repository and seeded random edits; and it does reuse what it can.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "compiler/parse/lex.h"
#include "compiler/parse/parse.h"

using namespace btgc;

namespace {

std::vector<std::string> repositoryBtgFiles() {
  std::vector<std::string> out;
  for (const char* dir : {"examples", "stdlib", "tests/golden"}) {
    std::filesystem::path root = std::filesystem::path(BTGC_SOURCE_ROOT) / dir;
    if (!std::filesystem::exists(root)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".btg") out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The AST dump, the comments and every diagnostic with its location, hint and notes.
std::string everything(const ast::File& file, const SourceMap& sources, const DiagnosticSink& sink) {
  std::string out = ast::dump(file, sources);
  for (const ast::Comment& c : file.comments)
    out += "comment " + std::to_string(c.span.file) + ":" + std::to_string(c.span.begin) + "-" +
           std::to_string(c.span.end) + " " + c.text + "\n";
  for (const ast::TopLevel& top : file.decls)
    if (top.doc) out += "doc " + std::to_string(top.doc->span.begin) + " " + top.doc->text + "\n";
  for (const Diagnostic& d : sink.diagnostics()) {
    out += std::string(info(d.kind).code) + " " + std::to_string(d.span.begin) + "-" +
           std::to_string(d.span.end) + " " + d.message + " | " + d.hint + "\n";
    for (const auto& note : d.notes) out += "  note " + std::to_string(note.span.begin) + " " + note.message + "\n";
  }
  return out;
}

struct Result {
  std::string text;
  std::string all;
};

Result parseText(const std::string& path, const std::string& text, ParseCache* cache, FileId padding) {
  SourceMap sources;
  for (FileId i = 0; i < padding; ++i) sources.add("/pad" + std::to_string(i), "");  // another FileId
  FileId id = sources.add(path, text);
  DiagnosticSink sink;
  ParseOptions options;
  options.cache = cache;
  ast::File file = Parse(sources, id, options, sink);
  return {text, everything(file, sources, sink)};
}

// One random edit of the kind typing makes: insert a snippet, or delete a few bytes.
std::string edit(std::string text, std::mt19937& random) {
  static const char* snippets[] = {" ", "\n", "x", ";", "(", ")", "{", "}", "\"", "/*", "*/", "// c\n",
                                   "1.5e", "-", "_", "#", "\n\n", "pre: A(x);", "not ", "\xC3\xA9", "\xC3"};
  std::uniform_int_distribution<std::size_t> at(0, text.size());
  std::size_t where = at(random);
  if (random() % 3 == 0 && !text.empty()) {
    where = std::min(where, text.size() - 1);
    text.erase(where, 1 + random() % 4);
  } else {
    text.insert(where, snippets[random() % (sizeof snippets / sizeof *snippets)]);
  }
  return text;
}

}  // namespace

TEST_CASE("a cached parse after random edits equals a parse from scratch, for every .btg file") {
  std::mt19937 random(7);  // seeded: the same edits every run
  ParseCache::Stats total;
  for (const std::string& path : repositoryBtgFiles()) {
    CAPTURE(path);
    ParseCache cache;
    std::string text = readFile(path);
    parseText(path, text, &cache, 0);
    for (int i = 0; i < 12; ++i) {
      // Mostly edits of the last text (an editing session); now and then back to an older one.
      text = i % 5 == 4 ? readFile(path) : edit(text, random);
      const FileId padding = static_cast<FileId>(i % 3);
      Result cached = parseText(path, text, &cache, padding);
      Result fresh = parseText(path, text, nullptr, padding);
      REQUIRE(cached.all == fresh.all);
      cache.dropUnused();
    }
    total.relexed += cache.stats().relexed;
    total.declarations_reused += cache.stats().declarations_reused;
    total.declarations_parsed += cache.stats().declarations_parsed;
  }
  // It is a cache: most parses relex only around the edit, most declarations are reused.
  MESSAGE("relexed " << total.relexed << ", reused " << total.declarations_reused << ", parsed "
                     << total.declarations_parsed);
  CHECK(total.relexed > 0);
  CHECK(total.declarations_reused > total.declarations_parsed);
}

TEST_CASE("Relex gives Lex's tokens and comments") {
  std::mt19937 random(11);
  for (const std::string& path : repositoryBtgFiles()) {
    CAPTURE(path);
    std::string old_text = readFile(path);
    SourceMap sources;
    DiagnosticSink sink;
    FileId old_id = sources.add(path, old_text);
    parse::LexedFile old = parse::Lex(sources.file(old_id), old_id, sink);
    for (int i = 0; i < 6; ++i) {
      std::string text = edit(old_text, random);
      FileId id = sources.add(path, text);
      DiagnosticSink relex_sink, lex_sink;
      std::optional<parse::LexedFile> relexed = parse::Relex(sources.file(id), id, old_text, old);
      parse::LexedFile lexed = parse::Lex(sources.file(id), id, lex_sink);
      if (!old.error_offsets.empty() || !lexed.error_offsets.empty()) {
        CHECK(!relexed);  // Lex() reports those
        continue;
      }
      REQUIRE(relexed);
      REQUIRE(relexed->tokens.size() == lexed.tokens.size());
      for (std::size_t k = 0; k < lexed.tokens.size(); ++k) {
        CHECK(relexed->tokens[k].type == lexed.tokens[k].type);
        CHECK(relexed->tokens[k].begin == lexed.tokens[k].begin);
        CHECK(relexed->tokens[k].end == lexed.tokens[k].end);
      }
      REQUIRE(relexed->comments.size() == lexed.comments.size());
      for (std::size_t k = 0; k < lexed.comments.size(); ++k) {
        CHECK(relexed->comments[k].text == lexed.comments[k].text);
        CHECK(relexed->comments[k].span == lexed.comments[k].span);
      }
    }
  }
}

TEST_CASE("an edit in one declaration parses only that one again") {
  std::string text = "domain d;\ntype block;\npredicate On(x: block, y: block);\n"
                     "action a(x: block, y: block) { pre: On(x, y); }\n";
  ParseCache cache;
  parseText("t.btg", text, &cache, 0);
  CHECK(cache.stats().declarations_parsed == 3);
  text.insert(text.find("type block") + 10, ", cube");  // every later declaration moves
  Result cached = parseText("t.btg", text, &cache, 0);
  CHECK(cached.all == parseText("t.btg", text, nullptr, 0).all);
  CHECK(cache.stats().relexed == 1);
  CHECK(cache.stats().declarations_parsed == 4);
  CHECK(cache.stats().declarations_reused == 2);
}
