// Output - the script of the tracking-error figure of a closed-loop run (tracking_error.png); make_figures
// (figures.h) writes it as DIR/tracking_error.gp and runs gnuplot on it. It reads the error columns of
// trajectory.csv (trajectory_csv.h). Top panel: e1..e9 over the start of the run, where the perturbation decays;
// bottom panel: |e1|..|e9| on a log scale over the whole run, floored at kErrorPlotFloor so that exact
// zeros still plot.
#pragma once

#include <string>

#include "runtime/output/figures.h"

namespace flightsim {

/// Smallest |e| drawn on the log-scale panel (m, rad); smaller values are drawn at it.
inline constexpr double kErrorPlotFloor = 1e-16;

/// The script text for a run of `duration` s: the top panel shows t = 0 .. min(duration, transient) s.
std::string tracking_error_script(const FigureLabels& labels, double duration, double transient, const CsvLayout& csv);

}  // namespace flightsim
