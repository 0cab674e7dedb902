// Output - the tracking section of a closed-loop run's report: the control law and its gains, the
// largest and the final error per coordinate, and when the error settles.
//
// summarize_tracking works on a Run in memory (tests feed it directly); format_tracking_report renders
// the markdown that format_report (report.h) appends as the report's last section. Coordinates are
// numbered from 1 as in MODEL.md; errors are e = q_ref − q in m (q1..q3) and rad (q4..q9).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "runtime/motion/closed_loop.h"
#include "runtime/motion/run.h"
#include "runtime/output/extreme.h"

namespace flightsim {

/// "Settled" means every |e_i| stays at or below this from some sample to the end of the run (m, rad).
inline constexpr double kSettledThreshold = 1e-6;

/// Everything the tracking section states, as values.
struct TrackingSummary {
  ClosedLoopOptions options;
  double rate = 0.0;             ///< Hz, the sample rate
  double step = 0.0;             ///< s, the RK4 step 1 / (rate · substeps)
  std::size_t rk4_steps = 0;     ///< steps taken
  std::vector<Extreme> largest;  ///< per coordinate: largest |e_i| (m or rad) and its time; ties keep the earliest
  params::VecQ final_error;      ///< |e_i| at the last sample
  /// s: the first sample time from which every |e_i| <= kSettledThreshold up to the end; nullopt when the
  /// last sample already exceeds it (or is not finite).
  std::optional<double> settled_at;
};

/// The summary of `run` (non-empty, with tracking errors) made with `options` at `rate` Hz.
TrackingSummary summarize_tracking(const Run& run, const ClosedLoopOptions& options, double rate);

/// The markdown section "## Tracking": the law (as in closed_loop.h), gains, step, initial perturbation,
/// the table of largest and final |e_i| and the settling time.
std::string format_tracking_report(const TrackingSummary& summary);

}  // namespace flightsim
