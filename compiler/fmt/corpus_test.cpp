// Every .btg file of the repository (examples, stdlib, golden tests, the hostile-input corpus):
// formatting is idempotent, keeps every token and comment in order, and keeps the meaning: the
// checked model (or the diagnostics, for files with errors) of the formatted file equals the
// original's. Files the formatter refuses must have lexical or syntax errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <random>
#include <fstream>
#include <sstream>

#include "compiler/check/check.h"
#include "compiler/fmt/fmt.h"
#include "compiler/parse/lex.h"
#include "compiler/parse/parse.h"

namespace btgc::fmt {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> repositoryFiles() {
  std::vector<fs::path> files;
  for (const char* dir : {"examples", "stdlib", "tests", "bench"}) {
    fs::path root = fs::path(BTGC_SOURCE_ROOT) / dir;
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".btg")
        files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> tokenTexts(const std::string& text) {
  SourceFile source("f", text);
  DiagnosticSink ignored;
  std::vector<std::string> texts;
  for (const parse::Token& t : parse::Lex(source, 0, ignored).tokens)
    texts.push_back(text.substr(t.begin, t.end - t.begin));
  return texts;
}

std::vector<std::string> commentTexts(const std::string& text) {
  SourceFile source("f", text);
  DiagnosticSink ignored;
  std::vector<std::string> texts;
  for (const ast::Comment& c : parse::Lex(source, 0, ignored).comments) {
    std::string body = c.text;
    while (!body.empty() && (body.back() == ' ' || body.back() == '\t' || body.back() == '\r'))
      body.pop_back();
    texts.push_back(body);
  }
  return texts;
}

// What the checker makes of `path` when its text is `text`: the model dump, or the diagnostics
// (code and message; lines move when formatting joins or splits lines).
std::string meaning(const std::string& path, const std::string& text) {
  RealFileSystem real;
  OverlayFileSystem overlay(&real);
  overlay.set(path, text);
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  SourceMap sources;
  DiagnosticSink diagnostics;
  CheckResult result = Check(path, overlay, sources, options, diagnostics);
  std::string out = result.domain ? model::dump(*result.domain) : "no model\n";
  for (const Diagnostic& d : diagnostics.diagnostics())
    out += std::string(info(d.kind).code) + " " + d.message + "\n";
  return out;
}

TEST_CASE("every .btg file of the repository formats idempotently and keeps its meaning") {
  std::size_t formatted_count = 0, refused = 0, changed = 0;
  for (const fs::path& path : repositoryFiles()) {
    CAPTURE(path.string());
    const std::string text = readFile(path);
    SourceMap sources;
    FileId file = sources.add(path.string(), text);
    DiagnosticSink diagnostics;
    std::optional<std::string> formatted = Format(sources, file, FormatOptions{}, diagnostics);
    if (!formatted) {
      ++refused;
      DiagnosticSink parse_diagnostics;
      Parse(sources, file, ParseOptions{}, parse_diagnostics);
      CHECK(parse_diagnostics.hasErrors());
      continue;
    }
    ++formatted_count;
    if (*formatted != text) ++changed;
    CHECK(Format(*formatted) == *formatted);
    CHECK(tokenTexts(*formatted) == tokenTexts(text));
    CHECK(commentTexts(*formatted) == commentTexts(text));
    CHECK(meaning(path.string(), *formatted) == meaning(path.string(), text));
    // The edits an editor would apply give the same text.
    std::string applied = text;
    std::vector<TextEdit> edits = FormattingEdits(text, *formatted);
    for (auto it = edits.rbegin(); it != edits.rend(); ++it)
      applied.replace(it->begin, it->end - it->begin, it->replacement);
    CHECK(applied == *formatted);
  }
  MESSAGE(formatted_count << " files formatted (" << changed << " changed), " << refused
                          << " refused for syntax errors");
  CHECK(formatted_count >= 150);
}

TEST_CASE("the layout depends on line breaks, not on spaces: random spacing formats the same") {
  // Every stretch of spaces between two tokens of the examples and the stdlib is replaced by a
  // random one (nothing where the tokens allow it, else 1-3 spaces or tabs); line breaks and
  // comments stay. The formatted text must not change. Seeded.
  std::mt19937 random(7);
  std::size_t files = 0;
  for (const fs::path& path : repositoryFiles()) {
    const std::string p = path.string();
    if (p.find("/examples/") == std::string::npos && p.find("/stdlib/") == std::string::npos) continue;
    CAPTURE(p);
    const std::string text = readFile(path);
    SourceFile source("f", text);
    DiagnosticSink ignored;
    parse::LexedFile lexed = parse::Lex(source, 0, ignored);
    auto wordy = [&](std::size_t i) {
      char c = text[lexed.tokens[i].begin];
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '"';
    };
    std::string perturbed;
    std::uint32_t copied = 0;
    for (std::size_t i = 1; i < lexed.tokens.size(); ++i) {
      std::uint32_t begin = lexed.tokens[i - 1].end, end = lexed.tokens[i].begin;
      std::string gap = text.substr(begin, end - begin);
      if (gap.find_first_not_of(" \t") != std::string::npos) continue;  // a line break or a comment
      perturbed += text.substr(copied, begin - copied);
      std::size_t spaces = std::uniform_int_distribution<std::size_t>(0, 3)(random);
      if (spaces == 0 && (wordy(i - 1) && wordy(i))) spaces = 1;  // `type a` stays two tokens
      for (std::size_t k = 0; k < spaces; ++k) perturbed += random() % 2 ? ' ' : '\t';
      copied = end;
    }
    perturbed += text.substr(copied);
    REQUIRE(tokenTexts(perturbed) == tokenTexts(text));
    CHECK(Format(perturbed) == Format(text));
    ++files;
  }
  CHECK(files >= 25);
}

}  // namespace
}  // namespace btgc::fmt
