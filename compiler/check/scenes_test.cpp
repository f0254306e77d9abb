#include <doctest/doctest.h>

#include "compiler/check/check_test_util.h"

using namespace btgc;
using namespace btgc::testing;

TEST_CASE("scene bodies: shapes, poses and properties in SI") {
  Checked c = checkText(R"(
type mug : movable;
scene s {
  robot panda: arm = urdf("robots/panda.urdf") at (0, 0, 0);
  fixture shelf: surface = box(1m, 40cm, 20mm) at (0.5, 0, 1) yaw 90deg color gray;
  object m: mug = cylinder(4cm, 10cm) at (0.5, 0.1m, 1.05) mass 250g color (0.1, 0.2, 0.3)
      keypoint handle = (0, 5cm, 0.05);
  object ball: movable = sphere(3cm) at (0.4, 0, 1) mass 0.1kg;
  fixture mark: surface = region(8cm, 8cm) at (0.6, 0, 0);
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const model::Scene& s = c.domain().scenes[0];
  REQUIRE(s.bodies.size() == 5);
  CHECK(s.bodies[0].shape.urdf_as_written == "robots/panda.urdf");
  const model::SceneBody& shelf = s.bodies[1];
  CHECK(shelf.shape.size[1] == doctest::Approx(0.4));
  CHECK(shelf.shape.size[2] == doctest::Approx(0.02));
  CHECK(shelf.pose.yaw == doctest::Approx(3.14159265358979 / 2));
  CHECK(shelf.color[0] == doctest::Approx(0.5f));
  const model::SceneBody& mug = s.bodies[2];
  CHECK(mug.shape.kind == model::Shape::Kind::Cylinder);
  CHECK(mug.mass == doctest::Approx(0.25));
  CHECK(mug.pose.position[1] == doctest::Approx(0.1));
  CHECK(mug.color[2] == doctest::Approx(0.3f));
  REQUIRE(mug.keypoints.size() == 1);
  CHECK(mug.keypoints[0].second[1] == doctest::Approx(0.05));
  CHECK(s.bodies[3].shape.size[0] == doctest::Approx(0.03));
  CHECK(s.bodies[4].shape.kind == model::Shape::Kind::Region);
  CHECK(c.domain().bare_numbers.empty());  // positions and offsets are metres
}

TEST_CASE("bare numbers in sizes, mass and yaw are recorded for W010") {
  Checked c = checkText(
      "scene s { object o: block = box(0.04, 4cm, 4cm) at (0, 0, 0) mass 0.1 yaw 1.5; }\n");
  REQUIRE(c.hasModel());
  CHECK(c.domain().bare_numbers.size() == 3);
}

TEST_CASE("an unknown shape is E054; a wrong arity E041; a bad size E044") {
  Checked c = checkText(R"(
scene s {
  fixture a: surface = cube(1m);
  fixture b: surface = box(1m, 1m);
  fixture c: surface = sphere(-1cm);
  fixture d: surface = sphere(1deg);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E054", "E041", "E044", "E044"});
  CHECK(c.first("E054")->message == "unknown shape 'cube'");
  CHECK(c.first("E054")->hint ==
        "shapes are box(x, y, z), cylinder(radius, height), sphere(radius), region(x, y), "
        "urdf(\"path\") and bin(x, y, z, wall)");
  CHECK(c.first("E041")->message == "shape 'box' takes 3 argument(s), 2 given");
}

TEST_CASE("robots need a urdf shape; objects a positive mass (E056)") {
  Checked c = checkText(R"(
scene s {
  robot r: arm = box(1m, 1m, 1m);
  object a: block = box(4cm, 4cm, 4cm);
  object b: block = box(4cm, 4cm, 4cm) mass 0kg;
  fixture t: surface = box(1m, 1m, 4cm);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E056", "E056", "E056"});
  CHECK(c.first("E056")->message == "robot 'r' needs a urdf(\"...\") shape");
  CHECK(c.diagnostics.diagnostics()[1].message == "object 'a' needs a mass");
  CHECK(c.diagnostics.diagnostics()[2].message == "object 'b' needs a positive mass");
}

TEST_CASE("a urdf file must exist (E001 at the string)") {
  Checked c = checkText("scene s { robot r: arm = urdf(\"robots/nope.urdf\"); }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E001"});
  CHECK(c.at(*c.first("E001")) == "\"robots/nope.urdf\"");
}

TEST_CASE("a urdf path is found next to the file first") {
  Files f;
  f.files["main.btg"] = "scene s { robot r: arm = urdf(\"my.urdf\"); }\n";
  f.files["my.urdf"] = "<robot name=\"x\"/>";
  Checked c = checkFiles(f);
  REQUIRE(c.hasModel());
  CHECK(c.domain().scenes[0].bodies[0].shape.urdf_path == "/virtual/my.urdf");
}

TEST_CASE("unknown scene properties are E055 with did-you-mean") {
  Checked c = checkText("scene s { object o: block = box(4cm, 4cm, 4cm) mass 1kg colour red; }\n");
  REQUIRE(c.codes() == std::vector<std::string>{"E055"});
  CHECK(c.first("E055")->message == "unknown scene property 'colour'");
  CHECK(c.first("E055")->hint == "did you mean 'color'?");
}

TEST_CASE("colors: a palette name or an (r, g, b) tuple in [0, 1] (E057)") {
  Checked c = checkText(R"(
scene s {
  fixture a: surface = box(1m, 1m, 1m) color rd;
  fixture b: surface = box(1m, 1m, 1m) color (1.5, 0, 0);
  fixture c: surface = box(1m, 1m, 1m) color (1, 0);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E057", "E057", "E057"});
  CHECK(c.first("E057")->message == "'rd' is not a color");
  CHECK(c.first("E057")->hint == "did you mean 'red'?");
  CHECK(c.diagnostics.diagnostics()[1].message == "(1.5, 0, 0) is not a color");
}

TEST_CASE("bin(x, y, z, wall) is a box outline with a wall thickness: an open box") {
  Checked c = checkText(R"(
scene s {
  object tub: movable = bin(7.5cm, 30cm, 7cm, 1.2cm) at (0, 0, 0) mass 2kg;
  fixture tray: surface = bin(20cm, 20cm, 3cm, 5mm);
}
)");
  INFO(c.dump());
  REQUIRE(c.hasModel());
  const model::Scene& scene = c.domain().scenes[0];
  const model::Shape& tub = scene.bodies[0].shape;
  CHECK(tub.kind == model::Shape::Kind::Box);  // everything that reads the outline sees a box
  CHECK(tub.size[1] == doctest::Approx(0.3));
  CHECK(tub.wall == doctest::Approx(0.012));
  CHECK(scene.bodies[1].shape.wall == doctest::Approx(0.005));
}

TEST_CASE("a bin's wall must leave an interior (E044); a bin takes four sizes (E041)") {
  Checked c = checkText(R"(
scene s {
  object wide_wall: movable = bin(6cm, 30cm, 7cm, 3cm) mass 1kg;
  object low: movable = bin(30cm, 30cm, 1cm, 2cm) mass 1kg;
  object short: movable = bin(30cm, 30cm, 1cm) mass 1kg;
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E044", "E044", "E041"});
  CHECK(c.first("E044")->message ==
        "expected a wall thinner than 0.03m (half the bin's narrower side, and less than its "
        "height), found 3cm");
}

TEST_CASE("positions are (x, y, z) of lengths (E044); properties are not repeated (E030)") {
  Checked c = checkText(R"(
scene s {
  fixture a: surface = box(1m, 1m, 1m) at (1, 2);
  fixture b: surface = box(1m, 1m, 1m) at (1, 2, 3deg);
  fixture c: surface = box(1m, 1m, 1m) yaw 1deg yaw 2deg keypoint k = (0, 0, 0) keypoint k = (1, 1, 1);
}
)");
  INFO(c.dump());
  REQUIRE(c.codes() == std::vector<std::string>{"E044", "E044", "E030", "E030"});
  CHECK(c.first("E044")->message == "expected a position (x, y, z), found a tuple of 2 element(s)");
}

TEST_CASE("scene items: types resolve (E031) and names are unique per scene (E030)") {
  Checked c = checkText(R"(
scene s {
  fixture a: surfce = box(1m, 1m, 1m);
  fixture a: surface = box(1m, 1m, 1m);
}
scene t { fixture a: surface = box(1m, 1m, 1m); }
)");
  INFO(c.dump());
  CHECK(c.codes() == std::vector<std::string>{"E031", "E030"});
}
