// Output - the figures of `flightsim workspace` (gnuplot, through figures.h's draw_figure):
//   translation_slices: horizontal (q1, q2) slices of the constant-orientation workspace at four heights
//     and one vertical (q1, q3) slice through the seed, coloured by κ, the cells just outside the region
//     marked by the limit that excludes them;
//   orientation_slice: the (q4, q5) slice of the orientation workspace through the seed, likewise;
//   excursions: the single-DOF excursions as bars, each end labelled with the limit that stops it.
// Each NAME.gp reads NAME.dat from its directory and is kept for re-plotting.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include "runtime/output/figures.h"
#include "runtime/output/workspace_json.h"
#include "runtime/workspace/datasheet.h"

namespace flightsim {

/// One figure's script and data, before they are written.
struct FigureFiles {
  std::string name;
  std::string script;
  std::string data;
};

FigureFiles translation_slices_figure(const workspace::Datasheet& sheet, const workspace::Limits& limits,
                                      const DatasheetLabels& labels);
FigureFiles orientation_slice_figure(const workspace::Datasheet& sheet, const workspace::Limits& limits,
                                     const DatasheetLabels& labels);
FigureFiles excursions_figure(const workspace::Datasheet& sheet, const DatasheetLabels& labels);

/// Writes the three figures' files into `dir` and runs `gnuplot` on each (messages to `err`, as
/// make_figures). Throws params::InputError only when a file cannot be written.
FigureResult make_workspace_figures(const workspace::Datasheet& sheet, const workspace::Limits& limits,
                                    const std::filesystem::path& dir, const DatasheetLabels& labels,
                                    const std::string& gnuplot, std::ostream& err);

}  // namespace flightsim
