#include "runtime/bt/xml_tree.h"

#include <doctest/doctest.h>

#include "runtime/bt/bt.h"

namespace btgc::bt {
namespace {

// On(x, s) and Clear(s); Pick(r, x, s); objects panda, a, table.
struct XmlDomain {
  model::Domain domain;
  model::Parameter param(const char* name) {
    model::Parameter p;
    p.name = domain.symbols.intern(name);
    return p;
  }
  XmlDomain() {
    model::Type object;  // types[0] is `object`, the type of everything here
    object.name = domain.symbols.intern("object");
    domain.types = {object};
    model::Predicate on;
    on.name = domain.symbols.intern("On");
    on.params = {param("x"), param("s")};
    model::Predicate clear;
    clear.name = domain.symbols.intern("Clear");
    clear.params = {param("s")};
    domain.predicates = {on, clear};
    model::ActionSchema pick;
    pick.name = domain.symbols.intern("Pick");
    pick.params = {param("r"), param("x"), param("s")};
    domain.actions = {pick};
    model::TaskSet set;
    set.name = domain.symbols.intern("Blocks");
    for (const char* o : {"panda", "a", "table"}) {
      model::Object object;
      object.name = domain.symbols.intern(o);
      set.objects.push_back(object);
    }
    model::Task easy;
    easy.name = domain.symbols.intern("easy");
    set.tasks = {easy};
    domain.task_sets = {set};
  }
};

struct Read {
  SourceMap sources;
  DiagnosticSink diags;
  std::optional<model::BehaviorTree> tree;
  Read(const XmlDomain& d, const std::string& xml) {
    tree = readTreeXml(sources.add("bt.xml", xml), sources, d.domain, 0, 0, diags);
  }
  std::string firstError() const {
    return diags.diagnostics().empty() ? "" : diags.diagnostics()[0].message;
  }
};

TEST_CASE("a BT.CPP v4 file in compact form reads back into tree data") {
  XmlDomain d;
  Read r(d, R"(<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="easy">
  <BehaviorTree ID="easy">
    <ReactiveFallback name="goal">
      <On x="a" s="table"/>
      <ReactiveSequence>
        <Inverter><Clear s="a"/></Inverter>
        <Pick s="table" r="panda" x="a"/>
      </ReactiveSequence>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel><Action ID="Pick"/></TreeNodesModel>
</root>)");
  REQUIRE_MESSAGE(r.tree, r.firstError());
  Tree tree(r.tree->root, LeafNames{&d.domain, &d.domain.task_sets[0]});
  REQUIRE(tree.size() == 5);
  CHECK(tree.label(0) == "ReactiveFallback");
  CHECK(tree.label(1) == "On(a, table)");
  CHECK(tree.label(3) == "not Clear(a)");
  CHECK(tree.label(4) == "Pick(panda, a, table)");  // ports by name, not by attribute order
}

TEST_CASE("explicit Action/Condition nodes and a tree chosen by task name") {
  XmlDomain d;
  Read r(d, R"(<root BTCPP_format="4">
  <BehaviorTree ID="other"><Sequence/></BehaviorTree>
  <BehaviorTree ID="easy"><Sequence><Condition ID="Clear" s="a"/><Action ID="Pick" r="panda" x="a" s="table"/></Sequence></BehaviorTree>
</root>)");
  REQUIRE_MESSAGE(r.tree, r.firstError());
  CHECK(r.tree->root.children.size() == 2);
  CHECK(r.tree->root.children[1].kind == model::BtNode::Kind::Action);
}

TEST_CASE("bad tree files are diagnostics with locations, never crashes") {
  XmlDomain d;
  {
    Read r(d, "<root><BehaviorTree ID=\"easy\"><Sequence></root>");
    CHECK_FALSE(r.tree);
    CHECK(r.diags.diagnostics().at(0).kind == DiagnosticKind::TreeFileMalformed);
  }
  {
    Read r(d, R"(<root><BehaviorTree ID="easy"><Sequence><Fly/></Sequence></BehaviorTree></root>)");
    CHECK(r.diags.diagnostics().at(0).kind == DiagnosticKind::UnknownTreeNode);
    CHECK(r.diags.diagnostics().at(0).span.begin == 40);
  }
  {
    Read r(
        d,
        R"(<root><BehaviorTree ID="easy"><On x="zz" s="table" colour="red"/></BehaviorTree></root>)");
    REQUIRE(r.diags.diagnostics().size() == 2);
    CHECK(r.firstError() == "<On>: 'zz' is not an object of task set 'Blocks'");
    CHECK(r.diags.diagnostics()[1].message == "<On>: has no port 'colour'");
  }
  {
    Read r(d, R"(<root><BehaviorTree ID="easy"><Pick r="panda"/></BehaviorTree></root>)");
    CHECK(r.firstError() == "<Pick>: port 'x' is missing");
  }
  {
    Read r(
        d,
        R"(<root><BehaviorTree ID="hard"><Sequence/></BehaviorTree><BehaviorTree ID="x"><Sequence/></BehaviorTree></root>)");
    CHECK(r.diags.diagnostics().at(0).kind == DiagnosticKind::TreeNotFound);
  }
  {
    Read r(
        d,
        R"(<root><BehaviorTree ID="easy"><Inverter><Pick r="panda" x="a" s="a"/></Inverter></BehaviorTree></root>)");
    CHECK(r.firstError() == "<Inverter>: can only negate a condition");
  }
}

}  // namespace
}  // namespace btgc::bt
