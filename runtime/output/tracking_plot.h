// Simulation - the tracking-error figure of a closed-loop run (tracking_error.png), drawn by gnuplot.
//
// Like plot.h: DIR receives tracking_error.gp, kept so that users can edit and re-plot
// (`cd DIR && gnuplot tracking_error.gp`); it reads the error columns of trajectory.csv
// (closed_loop_csv.h). Top panel: e1..e9 over the start of the run, where the perturbation decays;
// bottom panel: |e1|..|e9| on a log scale over the whole run, floored at kErrorPlotFloor so that exact
// zeros still plot.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include "runtime/output/plot.h"

namespace flightsim {

/// Smallest |e| drawn on the log-scale panel (m, rad); smaller values are drawn at it.
inline constexpr double kErrorPlotFloor = 1e-16;

/// The script text for a run of `duration` s: the top panel shows t = 0 .. min(duration, transient) s.
std::string tracking_error_script(const FigureLabels& labels, double duration, double transient);

/// Writes DIR/tracking_error.gp and runs `gnuplot` on it (DIR holds the closed-loop trajectory.csv).
/// The result and the messages on `err` follow make_figures (plot.h). Throws ref::InputError only when
/// the script cannot be written.
FigureResult make_tracking_figure(const std::filesystem::path& dir, const FigureLabels& labels, double duration,
                                  double transient, const std::string& gnuplot, std::ostream& err);

}  // namespace flightsim
