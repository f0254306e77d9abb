#include "runtime/sense/test_worlds.h"

#include <doctest/doctest.h>

#include <sstream>

#include "compiler/base/file_system.h"
#include "compiler/check/check.h"
#include "compiler/diagnostics/diagnostics.h"
#include "runtime/bt/bt.h"

namespace btgc::sense::testing {

namespace {

void load(Example& e, const std::string& path, const FileSystem& fs) {
  DiagnosticSink diags;
  CheckOptions options;
  options.import_paths = {std::string(BTGC_SOURCE_ROOT) + "/stdlib"};
  CheckResult result = Check(path, fs, e.sources, options, diags);
  for (const Diagnostic& d : diags.diagnostics()) {
    if (d.severity == Severity::Error) FAIL_CHECK(d.message);
  }
  REQUIRE(result.domain);
  e.domain = result.domain;
  REQUIRE(!e.domain->task_sets.empty());
  e.set = &e.domain->task_sets[0];
  e.scene = &e.domain->scenes.at(e.set->scene);
  e.robots = sim::loadSceneRobots(*e.scene, fs, e.sources, diags);
  REQUIRE(!diags.hasErrors());
}

}  // namespace

Example::Example(const std::string& file) {
  RealFileSystem fs;
  load(*this, std::string(BTGC_SOURCE_ROOT) + "/examples/" + file, fs);
}

Example::Example(const std::string& name, const std::string& source) {
  RealFileSystem real;
  OverlayFileSystem fs(&real);
  fs.set("/virtual/" + name, source);
  load(*this, "/virtual/" + name, fs);
}

std::unique_ptr<sim::World> Example::world() const {
  DiagnosticSink diags;
  std::unique_ptr<sim::World> w = sim::World::build(*domain, *scene, robots, diags);
  for (const Diagnostic& d : diags.diagnostics()) FAIL_CHECK(d.message);
  REQUIRE(w);
  return w;
}

model::ObjectIndex Example::object(const std::string& name) const {
  std::optional<model::ObjectIndex> o = set->findObject(domain->symbols.find(name));
  REQUIRE_MESSAGE(o, "no object " << name);
  return *o;
}

sim::BodyIndex Example::body(const std::string& name) const {
  return set->objects[object(name)].scene_body;
}

model::GroundLiteral Example::literal(const std::string& text) const {
  model::GroundLiteral lit;
  std::string rest = text;
  if (rest.rfind("not ", 0) == 0) {
    lit.negated = true;
    rest = rest.substr(4);
  }
  const std::size_t open = rest.find('(');
  std::optional<model::PredicateId> p = domain->findPredicate(rest.substr(0, open));
  REQUIRE_MESSAGE(p, "no predicate in " << text);
  lit.predicate = *p;
  std::istringstream args(rest.substr(open + 1, rest.find(')') - open - 1));
  for (std::string arg; std::getline(args, arg, ',');) {
    arg.erase(0, arg.find_first_not_of(' '));
    lit.args.push_back(object(arg));
  }
  return lit;
}

std::vector<ExecutionRecord> runActions(const Example& e, sim::World& world,
                                        const PredicateSensor& sensor,
                                        const std::vector<std::string>& actions, double max_time) {
  model::BtNode root;
  root.kind = model::BtNode::Kind::Sequence;
  for (const std::string& text : actions) {
    model::BtNode leaf;
    leaf.kind = model::BtNode::Kind::Action;
    const std::size_t open = text.find('(');
    const auto action = e.domain->findAction(text.substr(0, open));
    REQUIRE_MESSAGE(action, text);
    leaf.id = *action;
    leaf.args = e.literal("On" + text.substr(open)).args;  // the argument parser of literals
    root.children.push_back(std::move(leaf));
  }
  PhysicalBackend backend(world, sensor);
  bt::Tree tree(root, {e.domain.get(), e.set});
  bt::RunOptions options;
  options.max_time = max_time;
  bt::run(tree, backend, options);
  for (const ExecutionRecord& r : backend.executions())
    MESSAGE(r.action << " " << std::string(bt::statusName(r.status)) << " " << r.reason);
  world.settle(0.5);
  return backend.executions();
}

}  // namespace btgc::sense::testing
