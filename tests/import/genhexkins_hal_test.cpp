// The genhexkins HAL reader: both setp spellings, comments and other pins ignored, and every bad
// input named (missing pin, duplicate, bad number with its line, malformed base/platform pin).
#include "runtime/import/genhexkins_hal.h"

#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

namespace {

using flightsim::import::read_genhexkins_hal;
using flightsim::params::InputError;

// Every one of the 36 pins, coordinate value 100·body + 10·strut + axis (distinct, exactly representable).
std::string full_file() {
  std::string text = "loadrt genhexkins\n";
  const char* bodies[] = {"base", "platform"};
  for (int body = 0; body < 2; ++body)
    for (int strut = 0; strut < 6; ++strut)
      for (int axis = 0; axis < 3; ++axis)
        text += fmt::format("setp genhexkins.{}.{}.{} {}\n", bodies[body], strut, "xyz"[axis],
                            100 * body + 10 * strut + axis);
  return text;
}

std::string without_line(std::string text, const std::string& line) {
  const auto at = text.find(line + "\n");
  REQUIRE(at != std::string::npos);
  return text.erase(at, line.size() + 1);
}

std::string message_of(const std::string& text) {
  try {
    read_genhexkins_hal(text, "m.hal");
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("no InputError for:\n" << text);
  return {};
}

}  // namespace

TEST_CASE("the reader puts each pin's value at its strut and axis", "[import]") {
  const auto joints = read_genhexkins_hal(full_file(), "m.hal");
  for (int strut = 0; strut < 6; ++strut)
    for (int axis = 0; axis < 3; ++axis) {
      CHECK(joints.base[strut][axis] == 10 * strut + axis);
      CHECK(joints.platform[strut][axis] == 100 + 10 * strut + axis);
    }
}

TEST_CASE("the reader takes NAME = VALUE, signs, exponents, comments and ignores the other pins", "[import]") {
  std::string text = without_line(full_file(), "setp genhexkins.base.2.y 21");
  text = without_line(text, "setp genhexkins.platform.5.z 152");
  text = without_line(text, "setp genhexkins.base.0.x 0");
  text += "  genhexkins.base.2.y   =   +2.1e1   # the = spelling, tabs and a trailing comment\n";
  text += "\tsetp genhexkins.platform.5.z -1.52E2\r\n";
  text += "# setp genhexkins.base.0.x 999   (a commented-out line)\n";
  text += "setp genhexkins.base.0.x -0.5\n";
  text += "setp genhexkins.tool-offset 3\nsetp genhexkins.screw-lead 0\nsetp genhexkins.spindle-offset abc\n";
  text += "net x-pos genhexkins.base.4.x\n\n";
  const auto joints = read_genhexkins_hal(text, "m.hal");
  CHECK(joints.base[2][1] == 21.0);
  CHECK(joints.platform[5][2] == -152.0);
  CHECK(joints.base[0][0] == -0.5);
  CHECK(joints.base[4][0] == 40.0);
}

TEST_CASE("a missing value is an error naming every missing pin", "[import]") {
  const std::string text =
      without_line(without_line(full_file(), "setp genhexkins.base.3.z 32"), "setp genhexkins.platform.0.x 100");
  CHECK(message_of(text) ==
        "m.hal: missing genhexkins.base.3.z, genhexkins.platform.0.x (all 36 joint coordinates "
        "must be set)");
  CHECK_THAT(message_of("setp other.pin 1\n"), Catch::Contains("m.hal: no setp line of any genhexkins.base.N.x/y/z"));
}

TEST_CASE("a value given twice is an error naming the pin and both lines", "[import]") {
  CHECK(message_of(full_file() + "setp genhexkins.platform.1.y 5\n") ==
        "m.hal:38: genhexkins.platform.1.y is set twice (first on line 24)");
}

TEST_CASE("a value that is not a finite number is an error naming the pin and the line", "[import]") {
  const std::string base = without_line(full_file(), "setp genhexkins.base.1.x 10");
  CHECK(message_of(base + "setp genhexkins.base.1.x 1.5mm\n") ==
        "m.hal:37: genhexkins.base.1.x: '1.5mm' is not a finite number");
  CHECK(message_of(base + "setp genhexkins.base.1.x +-1\n") ==
        "m.hal:37: genhexkins.base.1.x: '+-1' is not a finite number");
  CHECK(message_of(base + "setp genhexkins.base.1.x inf\n") ==
        "m.hal:37: genhexkins.base.1.x: 'inf' is not a finite number");
  CHECK(message_of(base + "setp genhexkins.base.1.x 1e999\n") ==
        "m.hal:37: genhexkins.base.1.x: '1e999' is not a finite number");
  CHECK_THAT(
      message_of(base + "setp genhexkins.base.1.x [HEXAPOD]BASE_1_X\n"),
      Catch::Contains("m.hal:37: genhexkins.base.1.x: '[HEXAPOD]BASE_1_X' is not a finite number (INI substitutions"));
  CHECK(message_of(base + "setp genhexkins.base.1.x\n") == "m.hal:37: genhexkins.base.1.x: expected one value, got 0");
  CHECK(message_of(base + "setp genhexkins.base.1.x 1 2\n") ==
        "m.hal:37: genhexkins.base.1.x: expected one value, got 2");
}

TEST_CASE("a base or platform pin with a bad index or axis is rejected, not dropped", "[import]") {
  for (const char* pin :
       {"genhexkins.base.6.x", "genhexkins.platform.0.w", "genhexkins.base.00.x", "genhexkins.platform.1"}) {
    CAPTURE(pin);
    CHECK_THAT(message_of(full_file() + fmt::format("setp {} 1\n", pin)),
               Catch::StartsWith(fmt::format("m.hal:38: {}: not a genhexkins joint coordinate", pin)));
  }
}

// The six axes of `body` ("base-n" or "platform-n"), axis N = (N + 1, −N, 2) so every value is distinct.
std::string axes_lines(const std::string& body) {
  std::string text;
  for (int strut = 0; strut < 6; ++strut)
    text += fmt::format("setp genhexkins.{0}.{1}.x {2}\nsetp genhexkins.{0}.{1}.y {3}\nsetp genhexkins.{0}.{1}.z 2\n",
                        body, strut, strut + 1, -strut);
  return text;
}

TEST_CASE("joint axes are optional: none leaves them unset, all six of a body are read", "[import][axes]") {
  const auto plain = read_genhexkins_hal(full_file(), "m.hal");
  CHECK_FALSE(plain.base_axes);
  CHECK_FALSE(plain.platform_axes);
  const auto with_base = read_genhexkins_hal(full_file() + axes_lines("base-n"), "m.hal");
  REQUIRE(with_base.base_axes);
  CHECK_FALSE(with_base.platform_axes);
  for (std::size_t strut = 0; strut < 6; ++strut) {
    const double n = static_cast<double>(strut);
    CHECK((*with_base.base_axes)[strut] == flightsim::params::Point3{n + 1, -n, 2});
  }
  const auto both = read_genhexkins_hal(full_file() + axes_lines("base-n") + axes_lines("platform-n"), "m.hal");
  REQUIRE(both.platform_axes);
  CHECK((*both.platform_axes)[5] == flightsim::params::Point3{6, -5, 2});
  // The joints themselves are untouched by the axes.
  CHECK(both.base == plain.base);
  CHECK(both.platform == plain.platform);
}

TEST_CASE("partial, zero or malformed joint axes are errors naming the pins", "[import][axes]") {
  const std::string partial = without_line(full_file() + axes_lines("platform-n"), "setp genhexkins.platform-n.3.y -3");
  CHECK(message_of(partial) ==
        "m.hal: missing genhexkins.platform-n.3.y (the platform-n joint axes are set all six or not at all)");
  CHECK_THAT(message_of(full_file() + "setp genhexkins.base-n.0.x 1\n"),
             Catch::Contains("missing genhexkins.base-n.0.y, genhexkins.base-n.0.z, genhexkins.base-n.1.x"));
  std::string zero = full_file() + axes_lines("base-n");
  zero = without_line(zero, "setp genhexkins.base-n.2.x 3");
  zero = without_line(zero, "setp genhexkins.base-n.2.y -2");
  zero = without_line(zero, "setp genhexkins.base-n.2.z 2");
  zero += "setp genhexkins.base-n.2.x 0\nsetp genhexkins.base-n.2.y 0\nsetp genhexkins.base-n.2.z -0\n";
  CHECK(message_of(zero) == "m.hal: genhexkins.base-n.2.x/y/z: a joint axis must not be the zero vector");
  CHECK_THAT(message_of(full_file() + "setp genhexkins.base-n.6.x 1\n"),
             Catch::Contains("genhexkins.base-n.6.x: not a genhexkins joint coordinate"));
  CHECK_THAT(message_of(full_file() + axes_lines("base-n") + "setp genhexkins.base-n.1.z 4\n"),
             Catch::Contains("genhexkins.base-n.1.z is set twice"));
}
