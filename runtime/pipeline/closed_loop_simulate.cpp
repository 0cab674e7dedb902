// Simulation - the closed-loop simulate pipeline: options → RK4 run → files, report and messages.
#include "runtime/pipeline/closed_loop_simulate.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "runtime/output/closed_loop_csv.h"
#include "runtime/io/output_file.h"
#include "runtime/output/plot.h"
#include "runtime/output/report.h"
#include "runtime/motion/sampling.h"
#include "runtime/output/tracking_plot.h"
#include "runtime/output/tracking_report.h"

namespace flightsim {
namespace {

using Clock = std::chrono::steady_clock;
// The top panel of tracking_error.png spans this many decay times of the slowest error mode, so the
// transient has shrunk to about e^-10 (times a polynomial factor) by its right edge.
constexpr double kTransientDecayTimes = 10.0;
constexpr int kStagesPerStep = 4;  // RK4 calls the dynamics four times per step

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string engine_label(Engine engine) {
  return engine == Engine::Generated ? "generated" : "reference";
}

// Same exit statuses and messages as run_simulate: non-finite samples first, then leg-limit violations.
int exit_status(const Report& report, const std::filesystem::path& dir, std::ostream& err) {
  const std::string report_path = (dir / "report.md").string();
  if (report.non_finite.count > 0) {
    err << fmt::format(
        "flightsim simulate: numerical failure: {} sample(s) with non-finite results, the first at t = {} s "
        "(the closed loop diverged?); see {}\n",
        report.non_finite.count, report.non_finite.first_t, report_path);
    return kExitNumericalFailure;
  }
  if (!report.violations.empty()) {
    const LimitViolation& first = report.violations.front();
    err << fmt::format(
        "flightsim simulate: leg lengths leave the limits in {} interval(s); first: leg {} {} {} m from t = {} s "
        "to {} s (worst {} m); see {}\n",
        report.violations.size(), first.leg, first.below_min ? "below leg_min" : "above leg_max", first.limit,
        first.t_start, first.t_end, first.worst.value, report_path);
    return kExitNumericalFailure;
  }
  return kExitSuccess;
}

}  // namespace

int run_closed_loop_simulate(const Solver& solver, const SimulateOptions& options,
                             const ClosedLoopOptions& closed_loop, std::ostream& out, std::ostream& err) {
  const Motion motion = resolve_motion(options);
  const SampleGrid grid = make_sample_grid(resolve_duration(options, motion), options.rate);
  check_closed_loop_options(closed_loop, grid.rate);
  const std::filesystem::path dir(options.out_dir);
  ensure_output_directory(dir);

  const auto start = Clock::now();
  const ClosedLoopRun run = simulate_closed_loop(solver, motion.evaluate, grid, closed_loop);
  const double integration_time = seconds_since(start);
  write_closed_loop_csv_file(dir / "trajectory.csv", run.samples, run.errors);

  const std::string label = motion.label + " tracked by closed-loop forward dynamics";
  const ReportContext context{label, options.params_label, engine_label(solver.engine()), grid.rate};
  const Report report = compute_report(solver.params(), run.samples, context);
  const std::string text =
      format_report(report) + format_tracking_report(summarize_tracking(run, closed_loop, grid.rate));
  write_file_atomically(dir / "report.md", [&text](std::ostream& file) { file << text; });
  out << text << std::flush;
  err << fmt::format(
      "flightsim simulate: closed loop: {} RK4 steps ({} forward + {} inverse dynamics calls) in {:.3f} s, "
      "{:.2f} us per step; total {:.3f} s; wrote {}\n",
      run.rk4_steps, kStagesPerStep * run.rk4_steps + grid.count, kStagesPerStep * run.rk4_steps + grid.count,
      integration_time, run.rk4_steps > 0 ? 1e6 * integration_time / static_cast<double>(run.rk4_steps) : 0.0,
      seconds_since(start), (dir / "trajectory.csv").string());

  if (options.plots) {
    const FigureLabels labels{label, options.params_label};
    make_figures(solver.params(), run.samples, dir, labels, gnuplot_program(), err);
    const double decay = slowest_error_decay_rate(closed_loop.gains);
    const double transient = decay > 0.0 ? kTransientDecayTimes / decay : grid.duration();
    make_tracking_figure(dir, labels, grid.duration(), transient, gnuplot_program(), err);
  }
  return exit_status(report, dir, err);
}

}  // namespace flightsim
