// Pipeline - `flightsim simulate`: one motion source → one Run → trajectory.csv, report.md, figures.
//
// The source is a built-in scenario or a trajectory file sampled through inverse dynamics
// (motion/sampling.h), or, with closed-loop options, the same motion tracked by the integrated forward
// dynamics (motion/closed_loop.h). Whatever the source, the Run goes through the one CSV writer
// (output/trajectory_csv.h), the one report (output/report.h, a tracking section when the run has
// tracking errors) and the one figures module (output/figures.h).
// The run returns an outcome; mapping it to a process exit status is the CLI's job (cli/exit_codes.h).
// A failed outcome still leaves the CSV, the report and the figures written, so the user can see where
// and by how much.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "runtime/engine/solver.h"
#include "runtime/motion/closed_loop.h"
#include "runtime/motion/motion.h"

namespace flightsim {

/// The options of `flightsim simulate` (INTERFACE.md).
struct SimulateOptions {
  std::string scenario = "paper";              ///< "paper" | "spin" (ignored when trajectory_file is set)
  std::optional<std::string> trajectory_file;  ///< --trajectory FILE (trajectory_file.h format)
  std::optional<double> duration;              ///< s; default: the motion's own (paper 50 s, spin 60 s, file span)
  double rate = 100.0;                         ///< Hz; duration·rate must be a whole number
  std::string out_dir = "out";                 ///< created when missing
  bool plots = true;                           ///< false: --no-plots (no gnuplot run, no .gp/.dat files, no view.html)
  std::string params_label = "built-in defaults";  ///< names the parameters in titles and the report
  /// --dynamics forward: track the motion with the closed loop instead of sampling it (nullopt: inverse).
  std::optional<ClosedLoopOptions> closed_loop;
};

/// How a simulation ended. Anything but Completed is a numerical failure of the run.
enum class SimulationStatus {
  Completed,          ///< every sample finite, every leg inside the parameters' limits
  NonFiniteSamples,   ///< the solver returned non-finite numbers (a singular leg system, a diverged loop)
  LegLimitViolation,  ///< a leg length left the parameters' leg_min..leg_max
};

/// The outcome of run_simulate.
struct SimulationOutcome {
  SimulationStatus status = SimulationStatus::Completed;
  std::string message;  ///< when not Completed: what failed, where first, and the report to read
  bool completed() const { return status == SimulationStatus::Completed; }
};

/// The motion the options ask for, of `coordinates` (6 + n) coordinates: the scenarios drive the rings
/// that exist (for_coordinates), a trajectory file must have that many q columns. Throws
/// params::InputError for an unknown scenario or a bad trajectory file.
Motion resolve_motion(const SimulateOptions& options, int coordinates);

/// The duration to sample, s: options.duration or the motion's default. Throws params::InputError naming
/// --duration when it exceeds the motion's maximum (a trajectory file's time span).
double resolve_duration(const SimulateOptions& options, const Motion& motion);

/// Runs the whole pipeline: writes DIR/trajectory.csv and DIR/report.md (atomically), the figures
/// and the 3-D page DIR/view.html (output/view_page.h) unless options.plots is false, prints the report (markdown) on
/// `out` and timing and messages on `err`. A missing or failing gnuplot only produces a message. Progress appears on
/// stderr only when `err` is std::cerr, stderr is a terminal and the run has taken more than 2 s. Throws
/// params::InputError on bad options or input (check_closed_loop_options included), before any file is written.
SimulationOutcome run_simulate(const Solver& solver, const SimulateOptions& options, std::ostream& out,
                               std::ostream& err);

}  // namespace flightsim
