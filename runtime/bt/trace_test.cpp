#include "runtime/bt/trace.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/bt/symbolic_backend.h"
#include "runtime/bt/test_support.h"

namespace btgc::bt {

using Json = nlohmann::ordered_json;  // fields in the documented order
namespace {

using namespace testing;

TEST_CASE("the trace is JSON lines: a tree header, then time, transitions and backend fields") {
  NamedDomain d({"Done"}, {"Work"}, {"x"});
  SymbolicModel m;
  m.names = d.names();
  const AtomId done = m.atoms.intern({0, {0}});
  m.actions.push_back(GroundActionModel{0, {0}, {}, {}, {done}, {}});
  SymbolicBackend backend(m, SymbolicState{});
  Tree tree(rfb({cond(0, {0}), act(0, {0})}), d.names());
  std::ostringstream out;
  TraceRecorder recorder(out);
  RunOptions options;
  options.tick_period = 0.5;
  run(tree, backend, options, &recorder);

  std::istringstream in(out.str());
  std::string line;
  std::vector<Json> lines;
  while (std::getline(in, line)) lines.push_back(Json::parse(line));
  REQUIRE(lines.size() == 3);
  // Fields in the documented order, so that a trace reads like its format description.
  CHECK(out.str().rfind("{\"trace\":\"btgc\",\"version\":1,\"nodes\":", 0) == 0);
  CHECK(lines[1].begin().key() == "tick");
  CHECK(lines[0]["trace"] == "btgc");
  CHECK(lines[0]["nodes"].size() == 3);
  CHECK(lines[0]["nodes"][2]["label"] == "Work(x)");
  CHECK(lines[0]["nodes"][2]["parent"] == 0);
  CHECK(lines[0]["nodes"][0]["parent"].is_null());
  CHECK(lines[1]["tick"] == 1);
  CHECK(lines[1]["time"] == 0.0);
  CHECK(lines[1]["root"] == "RUNNING");
  CHECK(lines[1]["changes"][2] == Json::array({2, "IDLE", "RUNNING"}));
  CHECK(lines[1]["state"].empty());
  CHECK(lines[2]["time"] == 0.5);
  CHECK(lines[2]["root"] == "SUCCESS");
  CHECK(lines[2]["state"] == Json::array({"Done(x)"}));
}

TEST_CASE("compact changes hide resets and name halts") {
  NamedDomain d({}, {"Work"});
  Tree tree(seq({act(0)}), d.names());
  const std::vector<StatusChange> changes = {{1, NodeStatus::Idle, NodeStatus::Running, {}},
                                             {1, NodeStatus::Running, NodeStatus::Idle, {}},
                                             {0, NodeStatus::Success, NodeStatus::Idle, {}}};
  CHECK(compactChanges(tree, changes) == "Work():RUNNING Work():HALTED");
}

}  // namespace
}  // namespace btgc::bt
