// Motion - reading, validating and interpolating user trajectory CSV files.
#include "runtime/motion/trajectory_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "params/params.h"
#include "runtime/motion/cubic_spline.h"

namespace flightsim {
namespace {

/// The header's names: t, q1..q(coordinates), and the header line they make.
struct Columns {
  std::vector<std::string> names;
  std::string header;
  explicit Columns(int coordinates) : names{"t"}, header("t") {
    for (int j = 1; j <= coordinates; ++j) {
      names.push_back(fmt::format("q{}", j));
      header += "," + names.back();
    }
  }
};

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void fail_at(std::string_view source, std::size_t line, std::size_t column, const std::string& why) {
  const std::string name = column == 0 ? "t" : fmt::format("q{}", column);
  throw params::InputError(fmt::format("{}: line {}, column {} ({}): {}", source, line, column + 1, name, why));
}

double parse_field(std::string_view field, std::string_view source, std::size_t line, std::size_t column) {
  std::string_view token = trim(field);
  if (token.size() > 1 && token.front() == '+') token.remove_prefix(1);  // from_chars rejects '+'
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || error != std::errc() || end != token.data() + token.size())
    fail_at(source, line, column, fmt::format("'{}' is not a number", trim(field)));
  if (!std::isfinite(value)) fail_at(source, line, column, fmt::format("'{}' is not finite", trim(field)));
  return value;
}

void check_header(std::string_view line, std::string_view source, const Columns& columns) {
  const auto& kColumnNames = columns.names;
  const std::string& kHeader = columns.header;
  if (line == kHeader) return;
  const auto fields = split(line, ',');
  for (std::size_t c = 0; c < kColumnNames.size(); ++c) {
    if (c >= fields.size())
      throw params::InputError(
          fmt::format("{}: line 1, column {}: header ends early; expected exactly '{}'", source, c + 1, kHeader));
    if (fields[c] != kColumnNames[c])
      throw params::InputError(
          fmt::format("{}: line 1, column {}: header has '{}' where '{}' belongs; expected "
                      "exactly '{}'",
                      source, c + 1, fields[c], kColumnNames[c], kHeader));
  }
  throw params::InputError(fmt::format("{}: line 1, column {}: header has extra columns; expected exactly '{}'", source,
                                       kColumnNames.size() + 1, kHeader));
}

void parse_row(std::string_view line, std::size_t line_number, std::string_view source, TrajectoryTable& table) {
  const auto fields = split(line, ',');
  const std::size_t expected = table.q.size() + 1;
  if (fields.size() != expected)
    throw params::InputError(fmt::format("{}: line {}, column {}: expected {} columns (t,q1..q{}), got {}", source,
                                         line_number, std::min(fields.size(), expected) + 1, expected, table.q.size(),
                                         fields.size()));
  const double t = parse_field(fields[0], source, line_number, 0);
  if (!table.t.empty() && !(t > table.t.back()))
    fail_at(source, line_number, 0,
            fmt::format("time {} s is not greater than {} s on the previous row", t, table.t.back()));
  table.t.push_back(t);
  for (std::size_t j = 0; j < table.q.size(); ++j)
    table.q[j].push_back(parse_field(fields[j + 1], source, line_number, j + 1));
}

}  // namespace

TrajectoryTable parse_trajectory_csv(std::string_view text, std::string_view source, int coordinates) {
  const Columns columns(coordinates);
  TrajectoryTable table;
  table.source = std::string(source);
  table.q.resize(static_cast<std::size_t>(coordinates));
  auto lines = split(text, '\n');
  for (auto& line : lines)
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();  // trailing blank lines
  if (lines.empty())
    throw params::InputError(fmt::format("{}: line 1: empty file; expected header '{}'", source, columns.header));
  check_header(lines[0], source, columns);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty())
      throw params::InputError(fmt::format("{}: line {}, column 1 (t): blank line inside the data", source, i + 1));
    parse_row(lines[i], i + 1, source, table);
  }
  if (table.t.size() < kMinTrajectoryRows)
    throw params::InputError(
        fmt::format("{}: line {}, column 1 (t): only {} data rows; at least {} are needed for "
                    "the cubic spline",
                    source, lines.size() + 1, table.t.size(), kMinTrajectoryRows));
  return table;
}

TrajectoryTable read_trajectory_file(const std::string& path, int coordinates) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw params::InputError(fmt::format("--trajectory: cannot read '{}'", path));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw params::InputError(fmt::format("--trajectory: error while reading '{}'", path));
  return parse_trajectory_csv(text.str(), path, coordinates);
}

Motion trajectory_motion(const TrajectoryTable& table) {
  std::vector<CubicSpline> splines;
  splines.reserve(table.q.size());
  for (const auto& column : table.q) splines.emplace_back(table.t, column);
  const double start = table.t.front();
  const double span = table.t.back() - start;
  auto evaluate = [splines = std::move(splines), start, span](double tau) {
    const double t = start + std::clamp(tau, 0.0, span);
    MotionState state = MotionState::at_rest(static_cast<int>(splines.size()));
    for (int j = 0; j < state.q.size(); ++j) {
      const SplinePoint p = splines[static_cast<std::size_t>(j)].evaluate(t);
      state.q[j] = p.value;
      state.qd[j] = p.first;
      state.qdd[j] = p.second;
    }
    return state;
  };
  // Say so in the label when sample times are not the file's own.
  const std::string label =
      start == 0.0 ? "trajectory " + table.source
                   : fmt::format("trajectory {} (t = 0 at its first row, file time {} s)", table.source, start);
  return {label, span, span, std::move(evaluate)};
}

}  // namespace flightsim
