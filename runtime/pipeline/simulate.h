// Simulation - `flightsim simulate`: motion → samples → trajectory.csv, report.md, figures.
//
// Pipeline (each step usable on its own, see the headers named):
//   motion (scenario.h, trajectory_file.h) → make_sample_grid + sample_motion (sampling.h)
//   → write_trajectory_csv_file (trajectory_csv.h) → compute_report + format_report (report.h)
//   → make_figures (plot.h).
// Exit code 3 when a leg leaves the limits of the parameters (INTERFACE.md lists "pose outside the leg
// limits" among the numerical failures) or when the solver returns non-finite numbers at some sample
// (a singular leg system). The run still writes the CSV, the report and the figures, so the user can
// see where and by how much.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "runtime/motion/motion.h"
#include "runtime/engine/solver.h"

namespace flightsim {

/// The options of `flightsim simulate` (INTERFACE.md).
struct SimulateOptions {
  std::string scenario = "paper";                  ///< "paper" | "spin" (ignored when trajectory_file is set)
  std::optional<std::string> trajectory_file;      ///< --trajectory FILE (trajectory_file.h format)
  std::optional<double> duration;                  ///< s; default: the motion's own (paper 50 s, spin 60 s, file span)
  double rate = 100.0;                             ///< Hz; duration·rate must be a whole number
  std::string out_dir = "out";                     ///< created when missing
  bool plots = true;                               ///< false: --no-plots (no gnuplot run, no .gp/.dat files)
  std::string params_label = "built-in defaults";  ///< names the parameters in titles and the report
};

/// Exit codes of run_simulate (INTERFACE.md).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitNumericalFailure = 3;  ///< leg limits violated, or non-finite results

/// The motion the options ask for. Throws ref::InputError for an unknown scenario or a bad trajectory file.
Motion resolve_motion(const SimulateOptions& options);

/// The duration to sample, s: options.duration or the motion's default. Throws ref::InputError naming
/// --duration when it exceeds the motion's maximum (a trajectory file's time span).
double resolve_duration(const SimulateOptions& options, const Motion& motion);

/// Runs the whole pipeline: writes DIR/trajectory.csv and DIR/report.md (atomically), the figures
/// unless options.plots is false, prints the report (markdown) on `out` and messages on `err`.
/// A missing or failing gnuplot only produces a message. Progress appears on stderr only when `err`
/// is std::cerr, stderr is a terminal and the run has taken more than 2 s.
/// Returns kExitSuccess, or kExitNumericalFailure when a leg length leaves the parameters' limits or a
/// sample has non-finite results.
/// Throws ref::InputError on bad options or input, before any file is written.
int run_simulate(const Solver& solver, const SimulateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace flightsim
