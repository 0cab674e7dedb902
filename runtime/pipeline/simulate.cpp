// Simulation - the simulate pipeline: options → motion → samples → files and messages.
#include "runtime/pipeline/simulate.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "runtime/params/params.h"
#include "runtime/io/output_file.h"
#include "runtime/output/plot.h"
#include "runtime/output/report.h"
#include "runtime/motion/sampling.h"
#include "runtime/motion/scenario.h"
#include "runtime/output/trajectory_csv.h"
#include "runtime/motion/trajectory_file.h"

namespace flightsim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kProgressDelay = 2.0;        // s: short runs stay quiet
constexpr double kProgressInterval = 0.25;    // s between updates
constexpr double kDurationTolerance = 1e-12;  // relative: a duration typed as the span may differ by rounding

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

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

std::string engine_label(Engine engine) {
  return engine == Engine::Generated ? "generated" : "reference";
}

}  // namespace

Motion resolve_motion(const SimulateOptions& options) {
  if (options.trajectory_file) return trajectory_motion(read_trajectory_file(*options.trajectory_file));
  return builtin_scenario(options.scenario);
}

double resolve_duration(const SimulateOptions& options, const Motion& motion) {
  if (!options.duration) return motion.default_duration;
  const double duration = *options.duration;
  if (duration > motion.max_duration * (1.0 + kDurationTolerance))
    throw ref::InputError(fmt::format("--duration: {} s is longer than the {} ({} s); give at most {} s", duration,
                                      motion.label, motion.max_duration, motion.max_duration));
  return duration;
}

int run_simulate(const Solver& solver, const SimulateOptions& options, std::ostream& out, std::ostream& err) {
  const Motion motion = resolve_motion(options);
  const SampleGrid grid = make_sample_grid(resolve_duration(options, motion), options.rate);
  const std::filesystem::path dir(options.out_dir);
  ensure_output_directory(dir);

  ProgressMeter progress(err);
  auto stage = [&progress](std::string_view name) {
    return [&progress, name](std::size_t done, std::size_t total) { progress.update(name, done, total); };
  };
  const auto start = Clock::now();
  const std::vector<Sample> samples = sample_motion(solver, motion.evaluate, grid, stage("sampling"));
  const double sampling_time = seconds_since(start);
  write_trajectory_csv_file(dir / "trajectory.csv", samples, stage("writing trajectory.csv"));
  const double csv_time = seconds_since(start) - sampling_time;

  const ReportContext context{motion.label, options.params_label, engine_label(solver.engine()), grid.rate};
  const Report report = compute_report(solver.params(), samples, context, stage("report"));
  progress.finish();
  const std::string text = format_report(report);
  write_file_atomically(dir / "report.md", [&text](std::ostream& file) { file << text; });
  out << text << std::flush;
  err << fmt::format("flightsim simulate: {} samples: sampling {:.3f} s, CSV {:.3f} s, report {:.3f} s; wrote {}\n",
                     samples.size(), sampling_time, csv_time, seconds_since(start) - sampling_time - csv_time,
                     (dir / "trajectory.csv").string());

  if (options.plots)
    make_figures(solver.params(), samples, dir, {motion.label, options.params_label}, gnuplot_program(), err);

  if (report.non_finite.count > 0) {
    err << fmt::format(
        "flightsim simulate: numerical failure: {} sample(s) with non-finite results, the first at "
        "t = {} s; see {}\n",
        report.non_finite.count, report.non_finite.first_t, (dir / "report.md").string());
    return kExitNumericalFailure;
  }
  if (!report.violations.empty()) {
    const LimitViolation& first = report.violations.front();
    err << fmt::format(
        "flightsim simulate: leg lengths leave the limits in {} interval(s); first: leg {} {} {} m "
        "from t = {} s to {} s (worst {} m); see {}\n",
        report.violations.size(), first.leg, first.below_min ? "below leg_min" : "above leg_max", first.limit,
        first.t_start, first.t_end, first.worst.value, (dir / "report.md").string());
    return kExitNumericalFailure;
  }
  return kExitSuccess;
}

}  // namespace flightsim
