// Simulation - `flightsim simulate --dynamics forward`: the closed-loop pipeline, motion → RK4 run of the
// forward dynamics under the tracking controller (closed_loop.h) → trajectory.csv with error columns,
// report.md with a tracking section, the figures of plot.h and tracking_error.png.
//
// It shares everything but the sampling step with run_simulate (simulate.h): the same options, motion,
// grid, output directory, report, figures and exit codes. The rows describe the SIMULATED motion and
// the efforts the controller applied, so they differ from the inverse run's only by the tracking error.
#pragma once

#include <ostream>

#include "runtime/motion/closed_loop.h"
#include "runtime/pipeline/simulate.h"

namespace flightsim {

/// Runs the closed-loop pipeline: writes DIR/trajectory.csv (closed_loop_csv.h) and DIR/report.md
/// (atomically) and, unless options.plots is false, the figures; prints the report on `out`, timing and
/// messages on `err`. Returns kExitSuccess, or kExitNumericalFailure when a leg leaves the parameters'
/// limits or a sample is not finite (the state diverged). Throws ref::InputError on bad options
/// (check_closed_loop_options included), before any file is written.
int run_closed_loop_simulate(const Solver& solver, const SimulateOptions& options,
                             const ClosedLoopOptions& closed_loop, std::ostream& out, std::ostream& err);

}  // namespace flightsim
