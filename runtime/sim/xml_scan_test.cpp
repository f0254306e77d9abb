#include "runtime/sim/xml_scan.h"

#include <doctest/doctest.h>

namespace btgc::sim::xml {
namespace {

TEST_CASE("the scanner keeps elements, attributes and their offsets") {
  std::string text =
      "<?xml version=\"1.0\"?>\n<!-- a <comment> -->\n<robot name='r&amp;d'>\n"
      "  <link name=\"a\"><inertial/></link>\n</robot>\n";
  ScanResult r = scan(text);
  REQUIRE(r.root);
  CHECK(r.root->name == "robot");
  CHECK(r.root->attribute("name")->value == "r&d");
  const Element* link = r.root->child("link");
  REQUIRE(link);
  CHECK(text.substr(link->begin, 6) == "<link ");
  const Attribute* name = link->attribute("name");
  CHECK(text.substr(name->value_begin, name->value_end - name->value_begin) == "a");
  CHECK(link->child("inertial"));
  CHECK(r.root->childrenNamed("link").size() == 1);
}

TEST_CASE("the scanner reports the first malformation with its offset") {
  ScanResult mismatched = scan("<a>\n<b></c></a>");
  REQUIRE(mismatched.error);
  CHECK(mismatched.error->offset == 7);
  CHECK(mismatched.error->message == "end tag </c> does not match <b>");
  CHECK(scan("<a x=1/>").error->message == "expected a quoted value for attribute x");
  CHECK(scan("<a><!-- open").error->message == "unterminated comment");
  CHECK(scan("<a>").error->message == "element <a> is never closed");
  CHECK(scan("").error->message == "no document element");
}

}  // namespace
}  // namespace btgc::sim::xml
