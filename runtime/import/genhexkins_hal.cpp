// Import - reading genhexkins' joint coordinates from a LinuxCNC HAL file (see genhexkins_hal.h).
#include "runtime/import/genhexkins_hal.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include <fmt/format.h>

namespace flightsim::import {
namespace {

constexpr std::string_view kPrefix = "genhexkins.";
// The joints' points, then their optional axes (genhexkins' strut-length correction reads those).
constexpr std::array<std::string_view, 4> kBodies{"base", "platform", "base-n", "platform-n"};
constexpr std::size_t kPointBodies = 2;
constexpr std::size_t kSlots = kBodies.size() * 18;
constexpr std::string_view kAxes = "xyz";

// One of the 72 values: body 0..3 (base, platform, base-n, platform-n), strut 0..5, axis 0..2.
struct Coordinate {
  int body = 0;
  int strut = 0;
  int axis = 0;
  int slot() const { return (body * 6 + strut) * 3 + axis; }
};

std::string pin_name(const Coordinate& c) {
  return fmt::format("{}{}.{}.{}", kPrefix, kBodies[static_cast<std::size_t>(c.body)], c.strut, kAxes[c.axis]);
}

// The pins of `body` not set (line 0), in pin order.
std::vector<std::string> missing_pins(const std::array<int, kSlots>& line_of, int body) {
  std::vector<std::string> missing;
  for (int strut = 0; strut < 6; ++strut)
    for (int axis = 0; axis < 3; ++axis) {
      const Coordinate c{body, strut, axis};
      if (line_of[static_cast<std::size_t>(c.slot())] == 0) missing.push_back(pin_name(c));
    }
  return missing;
}

// A body's six joint axes, all given or none; each must be a non-zero vector.
std::optional<std::array<params::Point3, 6>> axes_of(const std::array<int, kSlots>& line_of,
                                                     const std::array<params::Point3, 6>& values, int body,
                                                     std::string_view source) {
  const std::vector<std::string> missing = missing_pins(line_of, body);
  if (missing.size() == 18) return std::nullopt;
  if (!missing.empty()) {
    throw params::InputError(fmt::format("{}: missing {} (the {} joint axes are set all six or not at all)", source,
                                         fmt::join(missing.begin(), missing.end(), ", "),
                                         kBodies[static_cast<std::size_t>(body)]));
  }
  for (int strut = 0; strut < 6; ++strut) {
    const params::Point3& v = values[static_cast<std::size_t>(strut)];
    if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) {
      throw params::InputError(fmt::format("{}: {}{}.{}.x/y/z: a joint axis must not be the zero vector", source,
                                           kPrefix, kBodies[static_cast<std::size_t>(body)], strut));
    }
  }
  return values;
}

std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t start = line.find_first_not_of(" \t\r");
  while (start != std::string_view::npos) {
    const std::size_t end = line.find_first_of(" \t\r", start);
    words.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    start = end == std::string_view::npos ? end : line.find_first_not_of(" \t\r", end);
  }
  return words;
}

// The pin and value words of a setp line in either HAL spelling, or nothing for any other line.
struct Assignment {
  std::string_view pin;
  std::vector<std::string_view> values;
};
std::optional<Assignment> assignment_of(const std::vector<std::string_view>& words) {
  if (words.size() >= 2 && words[0] == "setp") return Assignment{words[1], {words.begin() + 2, words.end()}};
  if (words.size() >= 2 && words[1] == "=") return Assignment{words[0], {words.begin() + 2, words.end()}};
  return std::nullopt;
}

// Which of the 36 coordinates `pin` is; nothing for the other genhexkins pins; InputError for a
// base/platform pin that is malformed.
std::optional<Coordinate> coordinate_of(std::string_view pin, const std::string& where) {
  if (!pin.starts_with(kPrefix)) return std::nullopt;
  const std::string_view rest = pin.substr(kPrefix.size());
  for (int body = 0; body < static_cast<int>(kBodies.size()); ++body) {
    const std::string_view stem = kBodies[static_cast<std::size_t>(body)];
    if (!rest.starts_with(stem) || rest.size() == stem.size() || rest[stem.size()] != '.') continue;
    const std::string_view tail = rest.substr(stem.size() + 1);  // "N.c"
    if (tail.size() != 3 || tail[0] < '0' || tail[0] > '5' || tail[1] != '.' ||
        kAxes.find(tail[2]) == std::string_view::npos) {
      throw params::InputError(
          fmt::format("{}: {}: not a genhexkins joint coordinate (expected {}{}.N.x, .y or "
                      ".z with N = 0..5)",
                      where, pin, kPrefix, stem));
    }
    return Coordinate{body, tail[0] - '0', static_cast<int>(kAxes.find(tail[2]))};
  }
  return std::nullopt;
}

double value_of(const Assignment& assignment, const std::string& where) {
  if (assignment.values.size() != 1) {
    throw params::InputError(
        fmt::format("{}: {}: expected one value, got {}", where, assignment.pin, assignment.values.size()));
  }
  const std::string_view text = assignment.values[0];
  // from_chars rejects a leading '+', which HAL accepts; "+-1" stays an error.
  const bool plus = text.starts_with('+');
  const std::string_view digits = plus ? text.substr(1) : text;
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  const bool sign_ok = !plus || !(digits.starts_with('-') || digits.starts_with('+'));
  if (!sign_ok || error != std::errc{} || end != digits.data() + digits.size() || !std::isfinite(value)) {
    const std::string hint =
        text.starts_with('[') ? " (INI substitutions are not expanded here: write the number itself)" : "";
    throw params::InputError(fmt::format("{}: {}: '{}' is not a finite number{}", where, assignment.pin, text, hint));
  }
  return value;
}

}  // namespace

GenhexkinsJoints read_genhexkins_hal(std::string_view text, std::string_view source) {
  std::array<int, kSlots> line_of{};  // 0: not given yet
  std::array<std::array<params::Point3, 6>, kBodies.size()> values{};
  int line_number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t newline = text.find('\n', start);
    std::string_view line =
        text.substr(start, newline == std::string_view::npos ? std::string_view::npos : newline - start);
    start = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
    ++line_number;
    line = line.substr(0, line.find('#'));
    const std::optional<Assignment> assignment = assignment_of(words_of(line));
    if (!assignment) continue;
    const std::string where = fmt::format("{}:{}", source, line_number);
    const std::optional<Coordinate> coordinate = coordinate_of(assignment->pin, where);
    if (!coordinate) continue;
    const double value = value_of(*assignment, where);
    int& first_line = line_of[static_cast<std::size_t>(coordinate->slot())];
    if (first_line != 0) {
      throw params::InputError(
          fmt::format("{}: {} is set twice (first on line {})", where, assignment->pin, first_line));
    }
    first_line = line_number;
    values[static_cast<std::size_t>(coordinate->body)][static_cast<std::size_t>(coordinate->strut)]
          [static_cast<std::size_t>(coordinate->axis)] = value;
  }
  std::vector<std::string> missing = missing_pins(line_of, 0);
  const std::vector<std::string> missing_platform = missing_pins(line_of, 1);
  missing.insert(missing.end(), missing_platform.begin(), missing_platform.end());
  if (missing.size() == 18 * kPointBodies) {
    throw params::InputError(
        fmt::format("{}: no setp line of any {}base.N.x/y/z or {}platform.N.x/y/z pin "
                    "(not a genhexkins HAL file?)",
                    source, kPrefix, kPrefix));
  }
  if (!missing.empty()) {
    throw params::InputError(fmt::format("{}: missing {} (all 36 joint coordinates must be set)", source,
                                         fmt::join(missing.begin(), missing.end(), ", ")));
  }
  return {values[0], values[1], axes_of(line_of, values[2], 2, source), axes_of(line_of, values[3], 3, source)};
}

GenhexkinsJoints load_genhexkins_hal_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw params::InputError(fmt::format("{}: cannot open the HAL file", path));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw params::InputError(fmt::format("{}: cannot read the HAL file", path));
  return read_genhexkins_hal(text.str(), path);
}

}  // namespace flightsim::import
