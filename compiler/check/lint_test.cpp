#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"

using namespace btgc;
using namespace btgc::testing;

namespace {
// Checks (expecting no errors) and lints `text`, which imports the prelude: an imported file's
// unused predicates are not reported, so only `text`'s own findings show.
Checked lintText(const std::string& text, LintOptions options = {}) {
  Files f;
  f.prelude = false;
  f.files["prelude.btg"] = kPrelude;
  f.files["main.btg"] = "import \"prelude.btg\";\n" + text;
  Checked c = checkFiles(f);
  INFO(c.dump());
  REQUIRE(c.hasModel());
  c.lint(std::move(options));
  return c;
}
}  // namespace

TEST_CASE("the examples lint clean") {
  for (const char* file : {"examples/blocks.btg", "examples/cover.btg"}) {
    Checked c = checkRepoFile(file);
    REQUIRE(c.hasModel());
    c.lint();
    INFO(file << "\n" << c.dump());
    CHECK(c.diagnostics.diagnostics().empty());
  }
}

TEST_CASE("W001: an atom both added and deleted") {
  Checked c = lintText(R"(
action A(r: arm, x: block) { pre: Holding(r, x); add: Holding(r, x), HandEmpty(r); del: Holding(r, x); }
)");
  REQUIRE(c.codes() == std::vector<std::string>{"W001"});
  CHECK(c.first("W001")->message == "'Holding(r, x)' is both added and deleted by 'A'");
  CHECK(c.first("W001")->notes.at(0).message == "deleted here");
}

TEST_CASE("W002: a precondition no action adds and no init holds, by unification over types") {
  Checked c = lintText(R"(
type cup : movable;
predicate Hot(x: movable);
predicate Cold(x: movable);
action Heat(x: cup) { add: Hot(x); }
action Serve(x: block) { pre: Hot(x); }
action Drink(x: cup) { pre: Hot(x); }
action Pour(x: movable) { pre: Cold(x); add: Cold(x); }
action Take(r: arm, y: movable) { pre: Holding(r, y), HandEmpty(r); add: Holding(r, y); del: HandEmpty(r); }
tasks T { objects r1: arm; init: HandEmpty(r1); }
)");
  INFO(c.dump());
  // Hot(x: block) can never hold: only cups get hot. Hot(x: cup) can. Cold is added by Pour
  // itself (over-approximation: some action adds it). Holding(r, y) is added by Take.
  REQUIRE(c.codes() == std::vector<std::string>{"W002"});
  CHECK(c.first("W002")->message ==
        "precondition 'Hot(x)' of 'Serve' is never true: no action adds it and no task starts with it");
}

TEST_CASE("W002 and W003 are off while some add: is a hole") {
  Checked c = lintText(R"(
predicate Hot(x: movable);
action Heat(x: block) { add: ?; }
action Serve(x: block) { pre: Hot(x); }
tasks T { objects a: block; task t: goal Hot(a); }
)");
  CHECK(c.count("W002") == 0);
  CHECK(c.count("W003") == 0);
}

TEST_CASE("W003: a goal not in init that no action adds") {
  Checked c = lintText(R"(
action Pick(r: arm, x: block) { pre: HandEmpty(r); add: Holding(r, x); del: HandEmpty(r); }
tasks T {
  objects r1: arm; objects a: block; objects s: surface;
  init: HandEmpty(r1), On(a, s);
  task held: goal Holding(r1, a);
  task there: goal On(a, s);
  task moved: goal On(a, a);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"W003"});
  CHECK(c.first("W003")->message ==
        "goal 'On(a, a)' of task 'moved' does not hold initially and no action adds it");
}

TEST_CASE("W004: a delete the precondition does not require; a wildcard delete may be required") {
  Checked c = lintText(R"(
action Put(r: arm, x: block, s: surface) {
  pre: Holding(r, x);
  add: On(x, s), HandEmpty(r);
  del: Holding(r, x), Clear(s);
}
action Lift(r: arm, x: block, s: surface) {
  pre: On(x, s), HandEmpty(r);
  add: Holding(r, x);
  del: On(x, _), HandEmpty(r);
}
tasks T { objects r1: arm; objects a: block; init: HandEmpty(r1), Clear(a); }
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"W004"});
  CHECK(c.first("W004")->message == "'Put' deletes 'Clear(s)', which its precondition does not require");
}

TEST_CASE("W005/W006: unused predicates and policies of the root file, marked unnecessary") {
  Files f;
  f.prelude = false;
  f.files["prelude.btg"] = kPrelude;
  f.files["main.btg"] = R"(
import "prelude.btg";
import "lib.btg";
predicate Spare(x: block);
predicate InInit(x: block);
policy idle(r: arm) { open(r); }
tasks T { objects a: block; init: InInit(a); }
)";
  f.files["lib.btg"] = "predicate LibraryOnly(x: block);\npolicy lib_idle(r: arm) { open(r); }\n";
  Checked c = checkFiles(f);
  REQUIRE(c.hasModel());
  c.lint();
  INFO(c.dump());
  CHECK(c.count("W005") == 1);
  CHECK(c.count("W006") == 1);
  CHECK(c.first("W006")->message == "policy template 'idle' is never used by an action");
  CHECK(c.first("W006")->unnecessary);
  bool spare = false, library = false, in_init = false;
  for (const Diagnostic& d : c.diagnostics.diagnostics()) {
    spare = spare || d.message == "predicate 'Spare' is never used";
    library = library || d.message.find("LibraryOnly") != std::string::npos;
    in_init = in_init || d.message.find("InInit") != std::string::npos;
    if (d.kind == DiagnosticKind::UnusedPredicate) CHECK(d.unnecessary);
  }
  CHECK(spare);
  CHECK_FALSE(library);  // imported files are libraries
  CHECK_FALSE(in_init);  // used by an init
}

TEST_CASE("W007: duplicate action models, up to renaming and reordering of parameters") {
  Checked c = lintText(R"(
action Pick(r: arm, x: block) { pre: HandEmpty(r); add: Holding(r, x); del: HandEmpty(r); }
action Grab(y: block, q: arm) { pre: HandEmpty(q); add: Holding(q, y); del: HandEmpty(q); }
action Other(r: arm, x: movable) { pre: HandEmpty(r); add: Holding(r, x); del: HandEmpty(r); }
tasks T { objects r1: arm; init: HandEmpty(r1); }
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"W007"});  // Other's x has another type
  CHECK(c.first("W007")->message == "action 'Grab' has the same model as 'Pick'");
}

TEST_CASE("W008: a keypoint the parameter's type does not have, with did-you-mean") {
  Checked c = lintText(R"(
type mug : movable keypoints(handle);
policy p(r: arm, x: movable, m: movable, s: surface) {
  reach(r, x.gasp, 0deg);
  reach(r, m.handle, 0deg);
  reach(r, s.rim, 0deg);
}
scene k { fixture bowl: surface = box(1m, 1m, 1m) keypoint rim = (0, 0, 0.1); }
action A(r: arm, x: movable, m: movable, s: surface) { policy: p; }
)");
  INFO(c.dump());
  // m.handle: a subtype (mug) has it; s.rim: a scene body of that type declares it.
  REQUIRE(c.codes() == std::vector<std::string>{"W008"});
  const Diagnostic& d = *c.first("W008");
  CHECK(d.message == "type 'movable' has no keypoint 'gasp'");
  CHECK(d.hint == "did you mean 'grasp'?");
  CHECK(c.sources.file(d.fixes.at(0).span.file).text().substr(d.fixes[0].span.begin, 4) == "gasp");
}

TEST_CASE("W009: an empty hyperparameter range") {
  Checked c = lintText(R"(
policy p(r: arm) { param d: length in [20cm, 4cm]; lift(r, d); }
action A(r: arm) { policy: p; }
)");
  REQUIRE(c.codes() == std::vector<std::string>{"W009"});
  CHECK(c.first("W009")->message == "range of 'd' is empty: [0.2m, 0.04m]");
}

TEST_CASE("W010: bare numbers where a unit is expected, with a fix that keeps their meaning") {
  Checked c = lintText(R"(
policy p(r: arm) { param d: length in [0, 20cm] = 0.05; lift(r, 0); lift(r, 0.1); }
action A(r: arm) { policy: p; }
scene s { object o: block = box(4cm, 4cm, 4cm) at (0.5, 0, 0) mass 0.1; }
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"W010", "W010", "W010"});
  const Diagnostic& d = *c.first("W010");
  CHECK(d.message == "bare number where a length is expected; write a unit, e.g. 0.05m");
  CHECK(d.fixes.at(0).replacement == "0.05m");
  CHECK(c.diagnostics.diagnostics()[2].message ==
        "bare number where a mass is expected; write a unit, e.g. 0.1kg");
}

TEST_CASE("btg-allow silences codes on the comment's line and the next one only") {
  Checked c = lintText(R"(
// btg-allow(W005)
predicate Spare1(x: block);
predicate Spare2(x: block);  // btg-allow(W005, W006)
// btg-allow(W005)

predicate Spare3(x: block);
// btg-allow(W001)
predicate Spare4(x: block);
)");
  std::vector<std::string> reported;
  for (const Diagnostic& d : c.diagnostics.diagnostics())
    if (d.kind == DiagnosticKind::UnusedPredicate) reported.push_back(d.message);
  CHECK(std::count(reported.begin(), reported.end(), "predicate 'Spare1' is never used") == 0);
  CHECK(std::count(reported.begin(), reported.end(), "predicate 'Spare2' is never used") == 0);
  CHECK(std::count(reported.begin(), reported.end(), "predicate 'Spare3' is never used") == 1);
  CHECK(std::count(reported.begin(), reported.end(), "predicate 'Spare4' is never used") == 1);
}

TEST_CASE("LintOptions::allowed silences a code everywhere") {
  LintOptions options;
  options.allowed = {DiagnosticKind::UnusedPredicate};
  Checked c = lintText("predicate Spare(x: block);\n", options);
  CHECK(c.count("W005") == 0);
}
