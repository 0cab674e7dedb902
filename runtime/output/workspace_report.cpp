// Output - report.md of the workspace datasheet (see workspace_report.h).
#include "runtime/output/workspace_report.h"

#include <iterator>

#include <fmt/format.h>

#include "runtime/output/report_numbers.h"

namespace flightsim {
namespace {

using report_numbers::num;

std::string pose_text(const params::Vec6& q) {
  return fmt::format("q1..q3 = ({}, {}, {}) m, q4..q6 = ({}, {}, {}) rad", num(q[0]), num(q[1]), num(q[2]), num(q[3]),
                     num(q[4]), num(q[5]));
}

std::string region_section(const workspace::RegionScan& scan, std::string_view unit, std::string_view step_unit) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "- volume: **{} ± {} {}** (connected to the seed pose; the error bound counts every\n",
                 num(scan.volume), num(scan.volume_error), unit);
  fmt::format_to(out, "  boundary cell as possibly empty or full: {} of {} cells)\n", scan.boundary,
                 scan.points_inside);
  fmt::format_to(out, "- grid: {} points per axis over", scan.grid.points);
  for (int axis = 0; axis < 3; ++axis)
    fmt::format_to(out, "{} q{} in [{}, {}]", axis == 0 ? "" : ",", scan.grid.coordinates[axis] + 1,
                   num(scan.grid.min[axis]), num(scan.grid.max[axis]));
  fmt::format_to(out, " (steps {}, {}, {} {})\n", num(scan.grid.step(0)), num(scan.grid.step(1)),
                 num(scan.grid.step(2)), step_unit);
  if (scan.capped)
    fmt::format_to(
        out, "- the region reaches the largest box scanned (±{} around the seed): the volume counts the box only\n",
        step_unit == "m" ? "the reach bound" : "pi");
  fmt::format_to(out, "- worst homogeneous condition number: **{}** at {}\n", num(scan.worst_condition),
                 pose_text(scan.worst_pose));
  return fmt::to_string(b);
}

}  // namespace

std::string workspace_report(const workspace::Datasheet& sheet, const workspace::DatasheetRequest& request,
                             const DatasheetLabels& labels) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "# Workspace datasheet (parameters: {})\n\n", labels.params);
  fmt::format_to(out, "## Single-DOF excursions from home\n\n");
  fmt::format_to(out, "Each coordinate alone, the others at home; the limit that stops each direction.\n\n");
  fmt::format_to(out, "| coordinate | min | stopped by | max | stopped by |\n|---|---|---|---|---|\n");
  for (int c = 0; c < 6; ++c) {
    const workspace::CoordinateExcursion& e = sheet.excursions[c];
    fmt::format_to(out, "| q{} ({}) | {} | {} | {} | {} |\n", c + 1, c < 3 ? "m" : "rad", num(e.min.value), e.min.limit,
                   num(e.max.value), e.max.limit);
  }
  fmt::format_to(out, "\n## Constant-orientation workspace (q4..q6 = {}, {}, {} rad)\n\n", num(request.attitude[0]),
                 num(request.attitude[1]), num(request.attitude[2]));
  fmt::format_to(out, "{}", region_section(sheet.translation, "m³", "m"));
  fmt::format_to(out, "\n## Constant-position orientation workspace (q1..q3 = {}, {}, {} m)\n\n",
                 num(request.position[0]), num(request.position[1]), num(request.position[2]));
  fmt::format_to(out, "{}", region_section(sheet.orientation, "rad³", "rad"));
  fmt::format_to(
      out,
      "\n## Speed\n\n{} poses evaluated (every stated limit, and κ inside) in {} s: **{} poses/s** on {} threads.\n",
      sheet.poses_evaluated, num(sheet.scan_seconds), num(sheet.poses_per_second()), workspace::evaluation_threads());
  return fmt::to_string(b);
}

}  // namespace flightsim
