// Pipeline - the simulate run: options → motion source → Run → files, report and outcome.
#include "runtime/pipeline/simulate.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <unistd.h>

#include "params/params.h"
#include "runtime/io/output_file.h"
#include "runtime/motion/run.h"
#include "runtime/motion/sampling.h"
#include "runtime/motion/scenario.h"
#include "runtime/motion/trajectory_file.h"
#include "runtime/output/figures.h"
#include "runtime/output/report.h"
#include "runtime/output/trajectory_csv.h"
#include "runtime/output/view_page.h"

namespace flightsim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kProgressDelay = 2.0;        // s: short runs stay quiet
constexpr double kProgressInterval = 0.25;    // s between updates
constexpr double kDurationTolerance = 1e-12;  // relative: a duration typed as the span may differ by rounding
// The top panel of tracking_error.png spans this many decay times of the slowest error mode, so the
// transient has shrunk to about e^-10 (times a polynomial factor) by its right edge.
constexpr double kTransientDecayTimes = 10.0;
constexpr int kStagesPerStep = 4;  // RK4 calls the dynamics four times per step

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Progress on an interactive stderr only: logs and pipes must not fill with carriage returns.
class ProgressMeter {
 public:
  explicit ProgressMeter(std::ostream& err)
      : err_(err), enabled_((&err == &std::cerr || &err == &std::clog) && ::isatty(STDERR_FILENO) == 1) {}
  void update(std::string_view stage, std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const double elapsed = seconds_since(start_);
    if (elapsed < kProgressDelay || elapsed - last_ < kProgressInterval) return;
    last_ = elapsed;
    shown_ = true;
    err_ << fmt::format("\r\033[Kflightsim simulate: {} {:3.0f}% ({} of {} samples)", stage,
                        100.0 * static_cast<double>(done) / static_cast<double>(total), done, total)
         << std::flush;
  }
  void finish() {
    if (shown_) err_ << "\r\033[K" << std::flush;  // clear the progress line
  }

 private:
  std::ostream& err_;
  bool enabled_;
  Clock::time_point start_ = Clock::now();
  double last_ = 0.0;
  bool shown_ = false;
};

std::string engine_label(Engine engine) { return engine == Engine::Generated ? "generated" : "reference"; }

// The motion source: the motion sampled through inverse dynamics, or tracked by the closed loop.
Run run_source(const Solver& solver, const Motion& motion, const SampleGrid& grid, const SimulateOptions& options,
               const ProgressFunction& progress) {
  if (options.closed_loop) return simulate_closed_loop(solver, motion.evaluate, grid, *options.closed_loop, progress);
  return Run{sample_motion(solver, motion.evaluate, grid, progress), {}};
}

std::string run_label(const Motion& motion, const SimulateOptions& options) {
  return options.closed_loop ? motion.label + " tracked by closed-loop forward dynamics" : motion.label;
}

// What the source did, for the timing line: the closed loop adds its RK4 work.
std::string source_work(const SimulateOptions& options, const SampleGrid& grid, double seconds) {
  if (!options.closed_loop) return "";
  const std::size_t steps = (grid.count - 1) * static_cast<std::size_t>(options.closed_loop->substeps);
  const std::size_t calls = kStagesPerStep * steps + grid.count;
  return fmt::format(" ({} RK4 steps, {} forward + {} inverse dynamics calls, {:.2f} us per step)", steps, calls, calls,
                     steps > 0 ? 1e6 * seconds / static_cast<double>(steps) : 0.0);
}

// Top panel span of tracking_error.png, s.
double tracking_window(const SimulateOptions& options, const SampleGrid& grid) {
  if (!options.closed_loop) return grid.duration();
  const double decay = slowest_error_decay_rate(options.closed_loop->gains);
  return decay > 0.0 ? kTransientDecayTimes / decay : grid.duration();
}

// Non-finite samples first (the other extremes may be NaN then), then leg-limit violations.
SimulationOutcome outcome_of(const Report& report, const Run& run, const std::filesystem::path& dir) {
  const std::string report_path = (dir / "report.md").string();
  if (report.non_finite.count > 0)
    return {SimulationStatus::NonFiniteSamples,
            fmt::format("numerical failure: {} sample(s) with non-finite results, the first at t = {} s{}; see {}",
                        report.non_finite.count, report.non_finite.first_t,
                        run.has_tracking() ? " (the closed loop diverged?)" : "", report_path)};
  if (!report.violations.empty()) {
    const LimitViolation& first = report.violations.front();
    return {SimulationStatus::LegLimitViolation,
            fmt::format("leg lengths leave the limits in {} interval(s); first: leg {} {} {} m from t = {} s to {} s "
                        "(worst {} m); see {}",
                        report.violations.size(), first.leg, first.below_min ? "below leg_min" : "above leg_max",
                        first.limit, first.t_start, first.t_end, first.worst.value, report_path)};
  }
  return {};
}

// DIR/view.html, or a line saying why not.
void write_replay_page(const params::Params& params, const Run& run, const std::filesystem::path& dir,
                       const std::string& label, const std::string& params_label, std::ostream& err) {
  const std::optional<ViewerBundle> bundle = viewer_bundle();
  if (!bundle) {
    err << "flightsim simulate: view.html not written: " << kNoViewerMessage << '\n';
    return;
  }
  write_view_page(dir / "view.html", *bundle, params, run, {ViewMode::Replay, label, params_label});
}

}  // namespace

Motion resolve_motion(const SimulateOptions& options, int coordinates) {
  if (options.trajectory_file) return trajectory_motion(read_trajectory_file(*options.trajectory_file, coordinates));
  return for_coordinates(builtin_scenario(options.scenario), coordinates);
}

double resolve_duration(const SimulateOptions& options, const Motion& motion) {
  if (!options.duration) return motion.default_duration;
  const double duration = *options.duration;
  if (duration > motion.max_duration * (1.0 + kDurationTolerance))
    throw params::InputError(fmt::format("--duration: {} s is longer than the {} ({} s); give at most {} s", duration,
                                         motion.label, motion.max_duration, motion.max_duration));
  return duration;
}

SimulationOutcome run_simulate(const Solver& solver, const SimulateOptions& options, std::ostream& out,
                               std::ostream& err) {
  params::require_platform(solver.params(), "simulate");
  const int coordinates = solver.params().coordinate_count();
  const Motion motion = resolve_motion(options, coordinates);
  const SampleGrid grid = make_sample_grid(resolve_duration(options, motion), options.rate);
  if (options.closed_loop) check_closed_loop_options(*options.closed_loop, grid.rate, coordinates);
  const std::filesystem::path dir(options.out_dir);
  ensure_output_directory(dir);

  ProgressMeter progress(err);
  auto stage = [&progress](std::string_view name) {
    return [&progress, name](std::size_t done, std::size_t total) { progress.update(name, done, total); };
  };
  const auto start = Clock::now();
  const Run run = run_source(solver, motion, grid, options, stage("sampling"));
  const double sampling_time = seconds_since(start);
  write_trajectory_csv_file(dir / "trajectory.csv", run, stage("writing trajectory.csv"));
  const double csv_time = seconds_since(start) - sampling_time;

  const std::string label = run_label(motion, options);
  const ReportContext context{label, options.params_label, engine_label(solver.engine()), grid.rate};
  Report report = compute_report(solver.params(), run.samples, context, stage("report"));
  if (options.closed_loop) report.tracking = summarize_tracking(run, *options.closed_loop, grid.rate);
  progress.finish();
  const std::string text = format_report(report);
  write_file_atomically(dir / "report.md", [&text](std::ostream& file) { file << text; });
  out << text << std::flush;
  err << fmt::format("flightsim simulate: {} samples{}: sampling {:.3f} s, CSV {:.3f} s, report {:.3f} s; wrote {}\n",
                     run.samples.size(), source_work(options, grid, sampling_time), sampling_time, csv_time,
                     seconds_since(start) - sampling_time - csv_time, (dir / "trajectory.csv").string());

  if (options.plots) {
    make_figures(solver.params(), run, dir, {label, options.params_label}, tracking_window(options, grid),
                 gnuplot_program(), err);
    write_replay_page(solver.params(), run, dir, label, options.params_label, err);
  }
  return outcome_of(report, run, dir);
}

}  // namespace flightsim
