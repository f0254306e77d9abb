#include "compiler/ground/testing/ground_test_util.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/render.h"

namespace btgc::ground::testing {

std::shared_ptr<const model::Domain> checkText(const std::string& text) {
  RealFileSystem real;
  OverlayFileSystem fs(&real);
  const std::string root = std::string(BTGC_SOURCE_ROOT) + "/tests/ground_test_input.btg";
  fs.set(root, text);
  SourceMap sources;
  DiagnosticSink diagnostics;
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  CheckResult result = Check(root, fs, sources, options, diagnostics);
  if (!result.domain) {
    std::ostringstream out;
    for (const Diagnostic& d : diagnostics.diagnostics()) {
      LineCol at = d.span.valid() ? sources.file(d.span.file).lineCol(d.span.begin) : LineCol{};
      out << "\n  " << info(d.kind).code << " line " << at.line << ": " << d.message;
    }
    throw std::runtime_error("the test domain does not check: " + out.str());
  }
  return result.domain;
}

namespace {

const char* kBlocksWorld = R"(
domain blocks;
import "std/manipulation.btg";

scene table_top {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: place = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  object a: block = box(4cm, 4cm, 4cm) at (0.45, -0.15, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.45, -0.05, 0.02) mass 0.1kg;
  object c: block = box(4cm, 4cm, 4cm) at (0.45, 0.05, 0.02) mass 0.1kg;
  object d: block = box(4cm, 4cm, 4cm) at (0.45, 0.15, 0.02) mass 0.1kg;
}

tasks Blocks in table_top {
  init: HandEmpty(panda), On(a, table), On(b, table), On(c, table), On(d, table),
        Clear(a), Clear(b), Clear(c), Clear(d);
  task easy:   goal On(a, b);
  task medium: goal On(c, b), On(b, a);
  task hard:   goal On(a, c), On(c, b), On(b, d);
}
)";

const char* kCoverWorld = R"(
domain cover;
import "std/manipulation.btg";

scene marked_table {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture table: surface = box(1.0m, 1.2m, 4cm) at (0.5, 0, -0.02);
  fixture place_a: place = region(8cm, 8cm) at (0.6, -0.2, 0);
  fixture place_b: place = region(8cm, 8cm) at (0.6, 0, 0);
  fixture place_c: place = region(8cm, 8cm) at (0.6, 0.2, 0);
  object a: block = box(4cm, 4cm, 4cm) at (0.4, -0.2, 0.02) mass 0.1kg;
  object b: block = box(4cm, 4cm, 4cm) at (0.4, 0, 0.02) mass 0.1kg;
  object c: block = box(4cm, 4cm, 4cm) at (0.4, 0.2, 0.02) mass 0.1kg;
}

tasks Cover in marked_table {
  init: HandEmpty(panda), On(a, table), On(b, table), On(c, table),
        Clear(a), Clear(b), Clear(c), Clear(place_a), Clear(place_b), Clear(place_c);
  task easy:   goal On(a, place_a);
  task medium: goal On(b, place_b), On(c, place_c);
  task hard:   goal On(b, place_a), On(a, place_c), On(c, place_b);
}
)";

}  // namespace

std::string blocksWith(const std::string& actions) { return std::string(kBlocksWorld) + actions; }

std::string exampleText(const std::string& name) {
  std::ifstream in(std::string(BTGC_SOURCE_ROOT) + "/examples/" + name);
  if (!in) throw std::runtime_error("no example " + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
std::string coverWith(const std::string& actions) { return std::string(kCoverWorld) + actions; }

}  // namespace btgc::ground::testing
