// Test helpers: check in-memory .btg files (an OverlayFileSystem over the real one, so the
// stdlib is reachable) and look at the diagnostics and the model.
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "compiler/check/check.h"
#include "compiler/check/lint.h"

namespace btgc::testing {

// A small vocabulary most tests build on (kept here, not imported from the stdlib, so a change
// to std/manipulation.btg cannot break unrelated checker tests).
inline const char* const kPrelude = R"(
type robot;
type arm : robot;
type surface keypoints(top);
type movable : surface keypoints(grasp);
type block : movable;
sense resting_on(x: movable, s: surface);
sense grasped(r: arm, x: movable);
sense gripper_empty(r: arm);
primitive open(r: arm);
primitive reach(r: arm, target: point, yaw: angle);
primitive lift(r: arm, d: length);
primitive above(p: point, d: length) -> point;
predicate On(x: movable, s: surface) sense resting_on(x, s);
predicate Holding(r: arm, x: movable) sense grasped(r, x);
predicate HandEmpty(r: arm) sense gripper_empty(r);
predicate Clear(s: surface);
)";

inline const std::string kDir = "/virtual";

struct Checked {
  SourceMap sources;
  DiagnosticSink diagnostics;
  CheckResult result;

  const model::Domain& domain() const { return *result.domain; }
  bool hasModel() const { return result.domain != nullptr; }
  // The codes of all diagnostics, in location order.
  std::vector<std::string> codes() {
    diagnostics.sortByLocation();
    std::vector<std::string> out;
    for (const Diagnostic& d : diagnostics.diagnostics()) out.push_back(info(d.kind).code);
    return out;
  }
  std::size_t count(const char* code) {
    auto c = codes();
    return static_cast<std::size_t>(std::count(c.begin(), c.end(), code));
  }
  const Diagnostic* first(const char* code) const {
    for (const Diagnostic& d : diagnostics.diagnostics())
      if (std::string(info(d.kind).code) == code) return &d;
    return nullptr;
  }
  // The source text a diagnostic points at.
  std::string at(const Diagnostic& d) const {
    return sources.file(d.span.file).text().substr(d.span.begin, d.span.end - d.span.begin);
  }
  std::uint32_t line(const Diagnostic& d) const {
    return sources.file(d.span.file).lineCol(d.span.begin).line;
  }
  // "E031 unknown type 'movabel'" lines, for failure messages.
  std::string dump() {
    diagnostics.sortByLocation();
    std::string out;
    for (const Diagnostic& d : diagnostics.diagnostics())
      out += std::string(info(d.kind).code) + " " + d.message + " [" + at(d) + "] " + d.hint + "\n";
    return out;
  }

  // Runs lint on a successful check, with suppressions.
  void lint(LintOptions options = {}) {
    options.sources = &sources;
    if (result.domain) Lint(*result.domain, result.files, options, diagnostics);
  }
};

struct Files {
  std::map<std::string, std::string> files;  // name under /virtual -> text
  std::string root = "main.btg";
  bool prelude = true;  // prepend kPrelude to the root
};

inline RealFileSystem& realFileSystem() {
  static RealFileSystem fs;
  return fs;
}

inline Checked checkFiles(const Files& in) {
  OverlayFileSystem fs(&realFileSystem());
  for (const auto& [name, text] : in.files)
    fs.set(kDir + "/" + name, name == in.root && in.prelude ? kPrelude + text : text);
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  Checked c;
  c.result = Check(kDir + "/" + in.root, fs, c.sources, options, c.diagnostics);
  return c;
}

// One root file `main.btg` = kPrelude + text.
inline Checked checkText(const std::string& text) {
  Files f;
  f.files["main.btg"] = text;
  return checkFiles(f);
}

// A repository file checked from disk (stdlib on the import path).
inline Checked checkRepoFile(const std::string& relative) {
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  Checked c;
  c.result = Check(std::string(BTGC_SOURCE_ROOT) + "/" + relative, realFileSystem(), c.sources,
                   options, c.diagnostics);
  return c;
}

}  // namespace btgc::testing
