#include <doctest/doctest.h>

#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "compiler/emit/emit.h"
#include "compiler/emit/test_domains.h"

using namespace btgc;

namespace {

// A strict reader for the XML subset BT.CPP files use (elements, double-quoted attributes, text,
// the five entities). It throws on anything malformed, so parsing is the well-formedness check.
struct Element {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<Element> children;
  std::string text;
  std::string attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return v;
    return {};
  }
};

class XmlReader {
 public:
  explicit XmlReader(const std::string& text) : s_(text) {}
  Element document() {
    skipSpace();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      i_ = s_.find("?>", i_);
      if (i_ == std::string::npos) fail("unterminated declaration");
      i_ += 2;
    }
    skipSpace();
    Element root = element();
    skipSpace();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error(why + " at byte " + std::to_string(i_));
  }
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string name() {
    std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == '-' || s_[i_] == ':' || s_[i_] == '.'))
      ++i_;
    if (b == i_) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string decode(const std::string& raw) {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') fail("'<' in text");
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      std::size_t end = raw.find(';', k);
      if (end == std::string::npos) fail("unterminated entity");
      std::string e = raw.substr(k, end - k + 1);
      static const std::map<std::string, char> entities{
          {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      auto it = entities.find(e);
      if (it == entities.end()) fail("unknown entity " + e);
      out += it->second;
      k = end;
    }
    return out;
  }
  Element element() {
    if (s_[i_] != '<') fail("expected '<'");
    ++i_;
    Element e;
    e.name = name();
    std::set<std::string> seen;
    while (true) {
      skipSpace();
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return e;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      std::string key = name();
      if (!seen.insert(key).second) fail("duplicate attribute " + key);
      skipSpace();
      if (s_[i_] != '=') fail("expected '='");
      ++i_;
      skipSpace();
      if (s_[i_] != '"') fail("expected '\"'");
      std::size_t end = s_.find('"', i_ + 1);
      if (end == std::string::npos) fail("unterminated attribute");
      e.attributes.push_back({key, decode(s_.substr(i_ + 1, end - i_ - 1))});
      i_ = end + 1;
    }
    while (true) {
      std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) fail("unterminated element " + e.name);
      e.text += decode(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        if (name() != e.name) fail("mismatched end tag of " + e.name);
        skipSpace();
        if (s_[i_] != '>') fail("expected '>'");
        ++i_;
        return e;
      }
      e.children.push_back(element());
    }
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

// The v4 rules a BT.CPP factory and Groot2 enforce on what we write.
void checkBtcppRules(const Element& root) {
  REQUIRE(root.name == "root");
  CHECK(root.attribute("BTCPP_format") == "4");
  std::set<std::string> tree_ids;
  std::map<std::string, std::set<std::string>> ports;  // declared node type -> its ports
  for (const Element& child : root.children) {
    if (child.name == "BehaviorTree") {
      CHECK(tree_ids.insert(child.attribute("ID")).second);  // unique IDs
      CHECK(child.children.size() == 1);
    } else {
      REQUIRE(child.name == "TreeNodesModel");
      for (const Element& decl : child.children) {
        CHECK((decl.name == "Action" || decl.name == "Condition"));
        std::set<std::string>& p = ports[decl.attribute("ID")];
        for (const Element& port : decl.children) {
          CHECK(port.name == "input_port");
          p.insert(port.attribute("name"));
        }
      }
    }
  }
  CHECK(tree_ids.count(root.attribute("main_tree_to_execute")) == 1);
  static const std::set<std::string> controls{"Sequence", "Fallback", "ReactiveSequence",
                                              "ReactiveFallback", "Inverter", "AlwaysSuccess"};
  std::function<void(const Element&)> visit = [&](const Element& e) {
    if (controls.count(e.name)) {
      CHECK(e.attributes.empty());
      if (e.name == "Inverter") CHECK(e.children.size() == 1);
      if (e.name == "AlwaysSuccess") CHECK(e.children.empty());
      if (e.name != "Inverter" && e.name != "AlwaysSuccess") CHECK_FALSE(e.children.empty());
    } else {
      INFO("node " << e.name);
      REQUIRE(ports.count(e.name) == 1);  // every node type is declared
      CHECK(e.children.empty());
      for (const auto& [key, value] : e.attributes) CHECK(ports[e.name].count(key) == 1);
      CHECK(e.attributes.size() == ports[e.name].size());
    }
    for (const Element& c : e.children) visit(c);
  };
  for (const Element& child : root.children)
    if (child.name == "BehaviorTree") visit(child.children.at(0));
}

}  // namespace

TEST_CASE("the XML is well-formed and follows the BT.CPP v4 rules") {
  model::Domain d = emit::testing::stackDomain();
  for (plan::TreeScope scope : {plan::TreeScope::Path, plan::TreeScope::Explored}) {
    plan::PlanOptions options;
    options.tree.scope = scope;
    std::string xml = emit::BtcppXml(d, emit::testing::treesOf(d, options));
    Element root = XmlReader(xml).document();
    checkBtcppRules(root);
    CHECK(root.attribute("main_tree_to_execute") == "stack");
  }
}

TEST_CASE("leaves are compact, ports are parameter names, negation is an Inverter") {
  model::Domain d = emit::testing::stackDomain();
  plan::PlanOptions options;
  options.tree.scope = plan::TreeScope::Path;
  options.tasks = {1};
  std::string xml = emit::BtcppXml(d, emit::testing::treesOf(d, options));
  CHECK(xml.find("  <BehaviorTree ID=\"hold\">\n"
                 "    <ReactiveFallback>\n"
                 "      <Sequence>\n"
                 "        <Holding r=\"panda\" x=\"b\"/>\n"
                 "        <Inverter>\n"
                 "          <Broken x=\"b\"/>\n"
                 "        </Inverter>\n"
                 "      </Sequence>\n") != std::string::npos);
  CHECK(xml.find("<Pick r=\"panda\" x=\"b\" s=\"table\"/>") != std::string::npos);
  CHECK(xml.find("<Action ID=") == xml.find("<Action ID=\"Pick\">"));  // only in the model
  CHECK(xml.find("    <Action ID=\"Pick\">\n"
                 "      <input_port name=\"r\" type=\"std::string\">arm</input_port>\n") !=
        std::string::npos);
  // Actions with holes are declared too: an editor may still place them.
  CHECK(xml.find("<Action ID=\"Push\">") != std::string::npos);
}

TEST_CASE("trees of several task sets get qualified IDs") {
  model::Domain d = emit::testing::stackDomain();
  model::TaskSet copy = d.task_sets[0];
  copy.name = d.symbols.intern("Other");
  d.task_sets.push_back(copy);
  std::vector<model::BehaviorTree> trees = emit::testing::treesOf(d);
  model::BehaviorTree other = trees[0];
  other.task_set = 1;
  trees.push_back(other);
  Element root = XmlReader(emit::BtcppXml(d, trees)).document();
  checkBtcppRules(root);
  CHECK(root.attribute("main_tree_to_execute") == "Stacks_stack");
  CHECK(root.children[2].attribute("ID") == "Other_stack");
}

TEST_CASE("reserved port names and special characters are made safe") {
  CHECK(emit::portName("x") == "x");
  CHECK(emit::portName("name") == "pname");
  CHECK(emit::portName("ID") == "pID");
  CHECK(emit::portName("_hidden") == "p_hidden");
  model::Domain d = emit::testing::stackDomain();
  d.task_sets[0].objects[2].name = d.symbols.intern("a&<b>");
  model::BehaviorTree tree;
  tree.task_set = 0;
  tree.task = 0;
  tree.root.kind = model::BtNode::Kind::Condition;
  tree.root.id = *d.findPredicate("Clear");
  tree.root.args = {2};
  std::string xml = emit::BtcppXml(d, {tree});
  CHECK(xml.find("<Clear s=\"a&amp;&lt;b&gt;\"/>") != std::string::npos);
  Element root = XmlReader(xml).document();
  CHECK(root.children[0].children[0].attribute("s") == "a&<b>");
}

TEST_CASE("an empty conjunction is AlwaysSuccess") {
  model::Domain d = emit::testing::stackDomain();
  model::BehaviorTree tree;
  tree.task_set = 0;
  tree.task = 0;
  std::string xml = emit::BtcppXml(d, {tree});
  CHECK(xml.find("<BehaviorTree ID=\"stack\">\n    <AlwaysSuccess/>\n") != std::string::npos);
  checkBtcppRules(XmlReader(xml).document());
}
