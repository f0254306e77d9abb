#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"
#include "compiler/check/load.h"

using namespace btgc;
using namespace btgc::testing;

TEST_CASE("an import cycle is E021 with the chain, and nothing loops") {
  Files f;
  f.prelude = false;
  f.root = "a.btg";
  f.files["a.btg"] = "import \"b.btg\";\ntype x;\n";
  f.files["b.btg"] = "import \"a.btg\";\ntype y;\n";
  Checked c = checkFiles(f);
  REQUIRE(c.codes() == std::vector<std::string>{"E021"});
  const Diagnostic& d = *c.first("E021");
  CHECK(d.message == "import cycle: /virtual/a.btg -> b.btg -> a.btg");
  CHECK(c.at(d) == "import \"a.btg\";");
  CHECK(c.result.files.size() == 2);
}

TEST_CASE("a file importing itself is a cycle") {
  Files f;
  f.prelude = false;
  f.files["main.btg"] = "import \"main.btg\";\n";
  Checked c = checkFiles(f);
  CHECK(c.codes() == std::vector<std::string>{"E021"});
}

TEST_CASE("a diamond import loads the shared file once") {
  Files f;
  f.prelude = false;
  f.files["main.btg"] = "import \"left.btg\";\nimport \"right.btg\";\n";
  f.files["left.btg"] = "import \"base.btg\";\ntype l : b;\n";
  f.files["right.btg"] = "import \"sub/../base.btg\";\ntype r : b;\n";
  f.files["base.btg"] = "type b;\n";
  Checked c = checkFiles(f);
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
  REQUIRE(c.hasModel());
  CHECK(c.result.files.size() == 4);
  CHECK(c.sources.size() == 4);
  CHECK(c.domain().types.size() == 4);  // object, b, l, r: base.btg's type declared once
  // Dependency order: the model lists a file's declarations after those of its imports.
  CHECK(c.domain().nameOf(c.domain().types[1].name) == "b");
}

TEST_CASE("a missing import is E020 at the import; a directory E002") {
  Files f;
  f.prelude = false;
  f.files["main.btg"] = "import \"missing.btg\";\nimport \"std\";\n";
  Checked c = checkFiles(f);
  REQUIRE(c.codes() == std::vector<std::string>{"E020", "E002"});
  CHECK(c.at(*c.first("E020")) == "import \"missing.btg\";");
  CHECK(c.first("E002")->message == "'std' is a directory, not a .btg file");
}

TEST_CASE("imports are found next to the importing file first, then on the import paths") {
  Files f;
  f.prelude = false;
  f.files["main.btg"] = "import \"lib/one.btg\";\nimport \"std/manipulation.btg\";\n";
  f.files["lib/one.btg"] = "import \"two.btg\";\n";  // relative to lib/
  f.files["lib/two.btg"] = "type two;\n";
  Checked c = checkFiles(f);
  INFO(c.dump());
  CHECK(c.diagnostics.diagnostics().empty());
  REQUIRE(c.hasModel());
  CHECK(c.domain().findType("two"));
  CHECK(c.domain().findType("block"));  // from the stdlib import path
}

TEST_CASE("an unreadable root is E001 at offset 0 of a registered file") {
  Checked c;
  OverlayFileSystem fs;
  c.result = Check("/virtual/none.btg", fs, c.sources, CheckOptions{}, c.diagnostics);
  REQUIRE(c.codes() == std::vector<std::string>{"E001"});
  const Diagnostic& d = *c.first("E001");
  CHECK(d.span.valid());
  CHECK(d.span.begin == 0);
  CHECK(c.sources.file(d.span.file).path() == "/virtual/none.btg");
  CHECK(c.result.files.empty());
  CHECK_FALSE(c.hasModel());
}

TEST_CASE("files over the size limit are E004") {
  OverlayFileSystem fs;
  fs.set("/virtual/main.btg", "import \"big.btg\";\n");
  fs.set("/virtual/big.btg", std::string(200, ' '));
  CheckOptions options;
  options.max_file_bytes = 100;
  Checked c;
  c.result = Check("/virtual/main.btg", fs, c.sources, options, c.diagnostics);
  REQUIRE(c.codes() == std::vector<std::string>{"E004"});
  CHECK(c.first("E004")->message == "'big.btg' is 200 bytes; the limit is 100");
}

TEST_CASE("search paths: the importing file's directory, then the import paths") {
  auto paths = check::searchPaths("std/x.btg", "/a/b/main.btg", {"/lib", "/more"});
  CHECK(paths == std::vector<std::string>{"/a/b/std/x.btg", "/lib/std/x.btg", "/more/std/x.btg"});
  CHECK(check::searchPaths("/abs/x.btg", "/a/main.btg", {"/lib"}) ==
        std::vector<std::string>{"/abs/x.btg"});
}
