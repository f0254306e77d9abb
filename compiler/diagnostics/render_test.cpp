#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "compiler/diagnostics/render.h"

using namespace btgc;

namespace {

// One file, one diagnostic at the first occurrence of `marked` on the file's text.
struct Fixture {
  SourceMap sources;
  FileId file;
  explicit Fixture(std::string text, std::string path = "dir/a.btg")
      : file(sources.add(std::move(path), std::move(text))) {}
  Span spanOf(std::string_view marked) const {
    auto at = sources.file(file).text().find(marked);
    REQUIRE(at != std::string::npos);
    return Span{file, static_cast<std::uint32_t>(at),
                static_cast<std::uint32_t>(at + marked.size())};
  }
};

Diagnostic makeDiagnostic(DiagnosticKind kind, Span span, std::vector<std::string> args) {
  DiagnosticSink sink;
  return sink.report(kind, span, std::move(args));
}

std::string text(const Diagnostic& d, const SourceMap& sources, RenderOptions options = {}) {
  std::ostringstream out;
  renderText(d, sources, options, out);
  return out.str();
}

}  // namespace

TEST_CASE("text: location, code, source line and an underline under the span") {
  Fixture f("type block;\nobject a: blok;\n");
  auto d = makeDiagnostic(DiagnosticKind::UnknownType, f.spanOf("blok"), {"blok"});
  CHECK(text(d, f.sources) ==
        "dir/a.btg:2:11: error[E031]: unknown type 'blok'\n"
        "object a: blok;\n"
        "          ^~~~\n");
}

TEST_CASE("text: notes with their own source line, then the hint") {
  Fixture f("type block;\nobject a: blok;\n");
  auto d = makeDiagnostic(DiagnosticKind::UnknownType, f.spanOf("blok"), {"blok"});
  d.notes.push_back({f.spanOf("block"), "'block' is declared here"});
  d.hint = "did you mean 'block'?";
  CHECK(text(d, f.sources) ==
        "dir/a.btg:2:11: error[E031]: unknown type 'blok'\n"
        "object a: blok;\n"
        "          ^~~~\n"
        "dir/a.btg:1:6: note: 'block' is declared here\n"
        "type block;\n"
        "     ^~~~~\n"
        "  = help: did you mean 'block'?\n");
}

TEST_CASE("text: a span over several lines underlines the rest of its first line only") {
  Fixture f("action A {\n  pre: ?;\n}\n");
  Span span{f.file, 7, 22};  // from "A" to the closing brace
  auto d = makeDiagnostic(DiagnosticKind::SyntaxError, span, {"bad"});
  CHECK(text(d, f.sources) == "dir/a.btg:1:8: error[E013]: bad\naction A {\n       ^~~\n");
}

TEST_CASE("text: the underline never runs past the end of the line") {
  CHECK(caretLine("abc", 2, 50) == " ^~");
  CHECK(caretLine("abc", 3, 1) == "  ^");
  CHECK(caretLine("abc", 4, 0) == "   ^");   // just past the end: a caret, no tail
  CHECK(caretLine("abc", 99, 5) == "   ^");  // a column beyond the line is clamped to its end
  CHECK(caretLine("abc", 1, 0) == "^");      // an empty span is one caret
}

TEST_CASE("text: tabs before the caret are kept so the caret lines up") {
  CHECK(caretLine("\t\tfoo", 3, 3) == "\t\t^~~");
}

TEST_CASE("text: non-ASCII and unprintable bytes take one column each") {
  // "é" is two bytes but one column; the NUL and the stray 0xFF byte are shown as U+FFFD.
  Fixture f(std::string("é\0\xFFx;\n", 6));
  Span x{f.file, 4, 5};
  auto d = makeDiagnostic(DiagnosticKind::InvalidCharacter, x, {"x"});
  CHECK(text(d, f.sources) ==
        "dir/a.btg:1:5: error[E010]: unexpected character 'x'\n"
        "é\xEF\xBF\xBD\xEF\xBF\xBDx;\n"
        "   ^\n");
}

TEST_CASE("text: a very long line is shown as a window around the caret") {
  std::string line(100000, 'a');
  line.replace(50000, 3, "bad");
  Fixture f(line + "\n");
  auto d = makeDiagnostic(DiagnosticKind::SyntaxError, f.spanOf("bad"), {"bad"});
  std::string rendered = text(d, f.sources);
  CHECK(rendered.size() < 500);
  std::istringstream lines(rendered);
  std::string header, shown, caret;
  std::getline(lines, header);
  std::getline(lines, shown);
  std::getline(lines, caret);
  CHECK(header == "dir/a.btg:1:50001: error[E013]: bad");
  CHECK(shown.substr(0, 3) == "...");
  CHECK(shown.substr(shown.size() - 3) == "...");
  CHECK(shown.substr(caret.find('^'), 3) == "bad");
  CHECK(caret.substr(caret.find('^')) == "^~~");
}

TEST_CASE("text: an empty source line prints no snippet") {
  Fixture f("domain d;\n");
  Span at_end{f.file, 10, 10};
  auto d = makeDiagnostic(DiagnosticKind::SyntaxError, at_end, {"expected a declaration"});
  CHECK(text(d, f.sources) == "dir/a.btg:2:1: error[E013]: expected a declaration\n");
}

TEST_CASE("text: a diagnostic without a valid span names the fallback path and does not crash") {
  SourceMap sources;
  auto d = makeDiagnostic(DiagnosticKind::FileNotFound, Span{}, {"x.btg", "No such file"});
  RenderOptions options;
  options.fallback_path = "x.btg";
  CHECK(text(d, sources, options) == "x.btg: error[E001]: cannot open 'x.btg': No such file\n");
  Span bogus{7, 0, 0};  // a FileId the map does not have
  auto e = makeDiagnostic(DiagnosticKind::SyntaxError, bogus, {"m"});
  CHECK(text(e, sources, options) == "x.btg: error[E013]: m\n");
}

TEST_CASE("text: --werror shows warnings as errors; display_path rewrites paths") {
  Fixture f("predicate P();\n", "/abs/dir/a.btg");
  auto d = makeDiagnostic(DiagnosticKind::UnusedPredicate, f.spanOf("P"), {"P"});
  RenderOptions options;
  CHECK(text(d, f.sources, options).rfind("/abs/dir/a.btg:1:11: warning[W005]:", 0) == 0);
  options.werror = true;
  options.display_path = [](const std::string&) { return std::string("a.btg"); };
  CHECK(text(d, f.sources, options).rfind("a.btg:1:11: error[W005]:", 0) == 0);
  CHECK(effectiveSeverity(d, options) == Severity::Error);
}

TEST_CASE("text: colours only when asked for") {
  Fixture f("object a: blok;\n");
  auto d = makeDiagnostic(DiagnosticKind::UnknownType, f.spanOf("blok"), {"blok"});
  CHECK(text(d, f.sources).find('\x1b') == std::string::npos);
  RenderOptions options;
  options.color = true;
  CHECK(text(d, f.sources, options).find("\x1b[1;31merror") != std::string::npos);
}

TEST_CASE("json: the documented fields, 1-based, end exclusive") {
  Fixture f("type block;\nobject a: blok;\n");
  auto d = makeDiagnostic(DiagnosticKind::UnknownType, f.spanOf("blok"), {"blok"});
  d.hint = "did you mean 'block'?";
  d.notes.push_back({f.spanOf("block"), "declared here"});
  d.fixes.push_back({f.spanOf("blok"), "block", "replace with 'block'"});
  auto json = nlohmann::json::parse(renderJson({locate(d, f.sources, {})}));
  REQUIRE(json.is_array());
  REQUIRE(json.size() == 1);
  const auto& j = json[0];
  CHECK(j["code"] == "E031");
  CHECK(j["severity"] == "error");
  CHECK(j["name"] == "unknown-type");
  CHECK(j["message"] == "unknown type 'blok'");
  CHECK(j["file"] == "dir/a.btg");
  CHECK(j["range"]["start"]["line"] == 2);
  CHECK(j["range"]["start"]["col"] == 11);
  CHECK(j["range"]["end"]["line"] == 2);
  CHECK(j["range"]["end"]["col"] == 15);
  CHECK(j["hint"] == "did you mean 'block'?");
  CHECK(j["notes"][0]["range"]["start"]["col"] == 6);
  CHECK(j["notes"][0]["message"] == "declared here");
  CHECK(j["fixes"][0]["replacement"] == "block");
  CHECK(j["fixes"][0]["title"] == "replace with 'block'");
}

TEST_CASE("json: an invalid span gives a null range; bad UTF-8 in a message does not throw") {
  SourceMap sources;
  auto d = makeDiagnostic(DiagnosticKind::InvalidCharacter, Span{}, {"\xFF"});
  auto json = nlohmann::json::parse(renderJson({locate(d, sources, {})}));
  CHECK(json[0]["range"].is_null());
  CHECK(json[0]["file"] == "btgc");
}

TEST_CASE("sarif: one run, every rule of the table, results with regions") {
  Fixture f("é blok;\n", "my dir/a.btg");
  auto d = makeDiagnostic(DiagnosticKind::UnknownType, f.spanOf("blok"), {"blok"});
  d.notes.push_back({f.spanOf("é"), "here"});
  d.fixes.push_back({f.spanOf("blok"), "block", "use 'block'"});
  RenderOptions options;
  options.utf16_columns = true;
  auto log = nlohmann::json::parse(renderSarif({locate(d, f.sources, options)}, "1.2.3"));
  CHECK(log["version"] == "2.1.0");
  REQUIRE(log["runs"].size() == 1);
  const auto& run = log["runs"][0];
  CHECK(run["tool"]["driver"]["name"] == "btgc");
  CHECK(run["tool"]["driver"]["version"] == "1.2.3");
  const auto& rules = run["tool"]["driver"]["rules"];
  REQUIRE(rules.size() == allDiagnosticKinds().size());
  CHECK(rules[static_cast<std::size_t>(DiagnosticKind::UnknownType)]["id"] == "E031");
  CHECK(rules[static_cast<std::size_t>(DiagnosticKind::UnknownType)]["name"] == "unknown-type");
  CHECK(rules[static_cast<std::size_t>(DiagnosticKind::UnknownType)]["shortDescription"]["text"] ==
        "unknown type '\xE2\x80\xA6'");
  const auto& result = run["results"][0];
  CHECK(result["ruleId"] == "E031");
  CHECK(result["level"] == "error");
  CHECK(result["message"]["text"] == "unknown type 'blok'");
  const auto& location = result["locations"][0]["physicalLocation"];
  CHECK(location["artifactLocation"]["uri"] == "my%20dir/a.btg");
  CHECK(location["region"]["startLine"] == 1);
  CHECK(location["region"]["startColumn"] == 3);  // UTF-16 units: 'é' is one, not two bytes
  CHECK(location["region"]["endColumn"] == 7);
  CHECK(result["relatedLocations"][0]["message"]["text"] == "here");
  CHECK(result["fixes"][0]["artifactChanges"][0]["replacements"][0]["insertedContent"]["text"] ==
        "block");
}
