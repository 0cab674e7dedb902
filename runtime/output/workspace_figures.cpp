// Output - the workspace figures (see workspace_figures.h).
#include "runtime/output/workspace_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "runtime/io/output_file.h"

namespace flightsim {
namespace {

using workspace::Grid3;
using workspace::RegionScan;

constexpr std::array<const char*, 10> kLimitColours{"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                                                    "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

std::string header(std::string_view name, std::string_view what, int width, int height) {
  return fmt::format(
      "# flightsim workspace: {1}.\n# Re-plot from this directory with: gnuplot {0}.gp\n"
      "set terminal pngcairo size {2},{3} noenhanced font 'Sans,11'\nset output '{0}.png'\n",
      name, what, width, height);
}

std::string axis_label(int coordinate) {
  static constexpr std::array<const char*, 6> kLabels{"q1 = x offset (m)", "q2 = y offset (m)", "q3 = z offset (m)",
                                                      "q4 = roll (rad)",   "q5 = pitch (rad)",  "q6 = yaw (rad)"};
  return kLabels[coordinate];
}

// One 2-D slice of a scan: grid axis `fixed` at index `at`; the other two axes are shown.
struct Slice {
  int fixed = 2;
  int at = 0;
};

// Data blocks of one slice into `data`, starting at gnuplot index `first_block`: block 0 holds every
// point of the slice as "x y kappa" (NaN outside the region, so that image leaves it blank); then one
// block per limit that excludes a point next to the region. Returns the plot command.
std::string slice_plot(const RegionScan& scan, const workspace::Limits& limits, const Slice& slice,
                       std::string_view file, int& next_block, std::string& data,
                       std::map<std::string, std::size_t>& colours) {
  const Grid3& grid = scan.grid;
  const int u = slice.fixed == 0 ? 1 : 0;
  const int v = slice.fixed == 2 ? 1 : 2;
  auto point = [&](int iu, int iv) {
    std::array<int, 3> c{};
    c[u] = iu;
    c[v] = iv;
    c[slice.fixed] = slice.at;
    return grid.index(c[0], c[1], c[2]);
  };
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  std::map<std::string, std::vector<std::pair<double, double>>> limiting;
  for (int iv = 0; iv < grid.points; ++iv) {
    for (int iu = 0; iu < grid.points; ++iu) {
      const std::size_t index = point(iu, iv);
      const bool in_region = scan.region[index] != 0;
      fmt::format_to(out, "{:.6g} {:.6g} {}\n", grid.value(u, iu), grid.value(v, iv),
                     in_region ? fmt::format("{:.6g}", scan.samples[index].condition) : std::string("NaN"));
      if (in_region || scan.samples[index].inside()) continue;
      const bool next_to_region = (iu > 0 && scan.region[point(iu - 1, iv)] != 0) ||
                                  (iu + 1 < grid.points && scan.region[point(iu + 1, iv)] != 0) ||
                                  (iv > 0 && scan.region[point(iu, iv - 1)] != 0) ||
                                  (iv + 1 < grid.points && scan.region[point(iu, iv + 1)] != 0);
      if (next_to_region)
        limiting[limits.describe(scan.samples[index].smallest, grid.pose(scan.seed, index))].emplace_back(
            grid.value(u, iu), grid.value(v, iv));
    }
    fmt::format_to(out, "\n");
  }
  std::string command = fmt::format("'{}' index {} using 1:2:3 with image notitle", file, next_block++);
  for (const auto& [name, points] : limiting) {
    fmt::format_to(out, "\n\n");
    for (const auto& [x, y] : points) fmt::format_to(out, "{:.6g} {:.6g}\n", x, y);
    const std::size_t colour = colours.try_emplace(name, colours.size()).first->second;
    command += fmt::format(", \\\n  '{}' index {} using 1:2 with points pt 7 ps 0.6 lc rgb '{}' title {}", file,
                           next_block++, kLimitColours[colour % kLimitColours.size()], gnuplot_quoted(name));
  }
  data += fmt::to_string(b);
  data += "\n\n";
  return command;
}

std::string panel_setup(const RegionScan& scan, const Slice& slice) {
  const Grid3& grid = scan.grid;
  const int u = slice.fixed == 0 ? 1 : 0;
  const int v = slice.fixed == 2 ? 1 : 2;
  const int fixed_coordinate = grid.coordinates[slice.fixed];
  const std::string unit = fixed_coordinate < 3 ? "m" : "rad";
  return fmt::format(
      "set title 'q{} = {:.4g} {}'\nset xlabel {}\nset ylabel {}\nset xrange [{:.6g}:{:.6g}]\n"
      "set yrange [{:.6g}:{:.6g}]\n",
      fixed_coordinate + 1, grid.value(slice.fixed, slice.at), unit, gnuplot_quoted(axis_label(grid.coordinates[u])),
      gnuplot_quoted(axis_label(grid.coordinates[v])), grid.min[u] - grid.step(u) / 2, grid.max[u] + grid.step(u) / 2,
      grid.min[v] - grid.step(v) / 2, grid.max[v] + grid.step(v) / 2);
}

// The palette spans the region's own range of κ, so that its variation shows.
std::string colour_scale(const RegionScan& scan) {
  double best = scan.worst_condition;
  for (std::size_t i = 0; i < scan.region.size(); ++i)
    if (scan.region[i] != 0) best = std::min(best, scan.samples[i].condition);
  const double top = std::isfinite(scan.worst_condition) ? std::max(scan.worst_condition, best * 1.001) : 1e3;
  return fmt::format(
      "set cbrange [{:.6g}:{:.6g}]\nset cblabel 'homogeneous condition number'\nset palette rgb 33,13,10\n"
      "set size ratio -1\nset key outside bottom center horizontal font ',9' title 'just outside, excluded by:'\n",
      best, top);
}

// Grid indices along `axis` the region occupies, lowest and highest.
std::pair<int, int> region_span(const RegionScan& scan, int axis) {
  int lowest = scan.grid.points, highest = -1;
  for (std::size_t i = 0; i < scan.region.size(); ++i) {
    if (scan.region[i] == 0) continue;
    const int c = scan.grid.cell(i)[axis];
    lowest = std::min(lowest, c);
    highest = std::max(highest, c);
  }
  return {lowest, highest};
}

FigureFiles slices_figure(std::string name, std::string what, const RegionScan& scan, const workspace::Limits& limits,
                          const std::vector<Slice>& slices, int columns, const DatasheetLabels& labels) {
  const int rows = static_cast<int>((slices.size() + columns - 1) / columns);
  FigureFiles files{name, header(name, what, std::max(620 * columns, 1000), 600 * rows), ""};
  files.script += colour_scale(scan);
  files.script += fmt::format("set multiplot layout {},{} title {}\n", rows, columns,
                              gnuplot_quoted(fmt::format("{} (parameters: {})", what, labels.params)));
  int next_block = 0;
  std::map<std::string, std::size_t> colours;
  for (const Slice& slice : slices) {
    const std::string plot = slice_plot(scan, limits, slice, name + ".dat", next_block, files.data, colours);
    files.script += panel_setup(scan, slice) + "plot " + plot + "\n";
  }
  files.script += "unset multiplot\n";
  return files;
}

}  // namespace

FigureFiles translation_slices_figure(const workspace::Datasheet& sheet, const workspace::Limits& limits,
                                      const DatasheetLabels& labels) {
  const RegionScan& scan = sheet.translation;
  const auto [low, high] = region_span(scan, 2);
  std::vector<Slice> slices;
  for (const double fraction : {0.125, 0.375, 0.625, 0.875})
    slices.push_back({2, low + static_cast<int>(std::lround(fraction * (high - low)))});
  const std::size_t seed = scan.grid.nearest(scan.seed);
  slices.push_back({1, scan.grid.cell(seed)[1]});
  return slices_figure("translation_slices", "Constant-orientation workspace, horizontal slices and a vertical one",
                       scan, limits, slices, 3, labels);
}

FigureFiles orientation_slice_figure(const workspace::Datasheet& sheet, const workspace::Limits& limits,
                                     const DatasheetLabels& labels) {
  const RegionScan& scan = sheet.orientation;
  const std::size_t seed = scan.grid.nearest(scan.seed);
  return slices_figure("orientation_slice", "Constant-position orientation workspace, slice through the seed", scan,
                       limits, {{2, scan.grid.cell(seed)[2]}}, 1, labels);
}

FigureFiles excursions_figure(const workspace::Datasheet& sheet, const DatasheetLabels& labels) {
  FigureFiles files{"excursions",
                    header("excursions", "single-DOF excursions from home and what stops them", 1400, 700), ""};
  for (int c = 0; c < 6; ++c) {
    const workspace::CoordinateExcursion& e = sheet.excursions[c];
    files.data += fmt::format("{} q{} {:.9g} {:.9g} \"{}\" \"{}\"\n", c % 3, c + 1, e.min.value, e.max.value,
                              e.min.limit, e.max.limit);
    if (c == 2) files.data += "\n\n";
  }
  // A double-quoted field of the data file is one string column (limit names have no double quotes).
  files.script += fmt::format(
      "set multiplot layout 1,2 title {}\nset style fill solid 0.5 border\nunset key\nset grid x\n"
      "set yrange [-0.7:2.7]\nset ytics ('q1 (x)' 0, 'q2 (y)' 1, 'q3 (z)' 2)\nset xlabel 'excursion from home (m)'\n"
      "set offsets graph 0.35, graph 0.35, 0, 0\n"
      "plot 'excursions.dat' index 0 using (($3+$4)/2):1:3:4:($1-0.3):($1+0.3) with boxxyerror lc rgb '#1f77b4', \\\n"
      "  '' index 0 using 3:1:5 with labels right offset -0.5,0 font ',9', \\\n"
      "  '' index 0 using 4:1:6 with labels left offset 0.5,0 font ',9'\n"
      "set ytics ('q4 (roll)' 0, 'q5 (pitch)' 1, 'q6 (yaw)' 2)\nset xlabel 'excursion from home (rad)'\n"
      "plot 'excursions.dat' index 1 using (($3+$4)/2):1:3:4:($1-0.3):($1+0.3) with boxxyerror lc rgb '#2ca02c', \\\n"
      "  '' index 1 using 3:1:5 with labels right offset -0.5,0 font ',9', \\\n"
      "  '' index 1 using 4:1:6 with labels left offset 0.5,0 font ',9'\n"
      "unset multiplot\n",
      gnuplot_quoted(fmt::format(
          "Single-DOF excursions from home, labelled with the limit that stops each (parameters: {})", labels.params)));
  return files;
}

FigureResult make_workspace_figures(const workspace::Datasheet& sheet, const workspace::Limits& limits,
                                    const std::filesystem::path& dir, const DatasheetLabels& labels,
                                    const std::string& gnuplot, std::ostream& err) {
  const std::array<FigureFiles, 3> figures{translation_slices_figure(sheet, limits, labels),
                                           orientation_slice_figure(sheet, limits, labels),
                                           excursions_figure(sheet, labels)};
  std::vector<std::string> names;
  for (const FigureFiles& figure : figures) {
    write_file_atomically(dir / (figure.name + ".dat"), [&figure](std::ostream& out) { out << figure.data; });
    write_file_atomically(dir / (figure.name + ".gp"), [&figure](std::ostream& out) { out << figure.script; });
    names.push_back(figure.name);
  }
  return draw_figures(dir, names, gnuplot, {"flightsim workspace", "workspace.json and report.md"}, err);
}

}  // namespace flightsim
