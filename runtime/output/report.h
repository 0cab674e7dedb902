// Output - the run's report, the one for every motion source: extremes, leg-limit violations,
// singularities, neglected coupling, and the optional tracking section of a closed-loop run
// (tracking_report.h).
//
// compute_report works on samples in memory (tests feed it directly); format_report renders the
// markdown that run_simulate prints on stdout and writes to DIR/report.md. Legs and rings are
// numbered from 1 as in MODEL.md. Ties keep the earliest sample.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "params/params.h"
#include "runtime/motion/sampling.h"
#include "runtime/output/extreme.h"
#include "runtime/output/tracking_report.h"

namespace flightsim {

/// Largest and smallest force of one leg, N.
struct LegForceRange {
  Extreme max, min;
};

/// Length range of one leg, m.
struct LegLengthRange {
  Extreme min, max;
};

/// A run of consecutive samples in which one leg is below leg_min (or above leg_max).
struct LimitViolation {
  int leg = 0;              ///< 1..6
  bool below_min = false;   ///< true: L < leg_min; false: L > leg_max
  double limit = 0.0;       ///< m, the limit violated
  double t_start = 0.0;     ///< s, first violating sample
  double t_end = 0.0;       ///< s, last violating sample of the run
  std::size_t samples = 0;  ///< samples in the run
  Extreme worst;            ///< m: the shortest (below) or longest (above) length in the run
};

/// Closest approach of a three-ring machine to the gimbal singularity: |det W| → 0, W the ring axes in
/// B as columns (ref::gimbal_determinant; |cos q8| for the default axes).
struct GimbalApproach {
  double min_abs_determinant = 0.0;                 ///< min over samples of |det W|, 0 at the singularity
  double t = 0.0;                                   ///< s
  params::Vec3 ring_angles = params::Vec3::Zero();  ///< rad: q7, q8, q9 at that sample
};

/// Worst conditioning of the leg Jacobian along the run (runtime/engine/conditioning.h).
struct LegConditioning {
  double max_condition = 0.0;  ///< max over samples of cond(J_L), 2-norm, m and rad columns
  double t = 0.0;              ///< s
};

/// How much the terms the paper neglects (ref::Coupling::PaperNeglected) change the leg forces.
struct CouplingEffect {
  double max_difference = 0.0;  ///< N: max over samples and legs of |F_full − F_paper|
  int leg = 0;                  ///< 1..6, where that maximum occurs
  double t = 0.0;               ///< s
  double max_abs_force = 0.0;   ///< N: largest |F| of the run (the solver's forces)
  double percent = 0.0;         ///< 100 · max_difference / max_abs_force (0 when no force)
};

/// Samples where the solver returned a non-finite number (a singular leg system): a numerical failure.
struct NonFiniteSamples {
  std::size_t count = 0;
  double first_t = 0.0;  ///< s, first such sample (meaningful when count > 0)
};

/// Labels that only the caller knows.
struct ReportContext {
  std::string motion_label;  ///< e.g. "paper scenario"
  std::string params_label;  ///< e.g. "built-in defaults" or the parameter file name
  std::string engine_label;  ///< e.g. "generated"
  double rate = 0.0;         ///< Hz
};

/// Everything the report states, as values.
struct Report {
  ReportContext context;
  std::size_t sample_count = 0;
  double duration = 0.0;  ///< s, time of the last sample
  std::array<LegForceRange, 6> leg_forces{};
  std::vector<std::string> ring_names;  ///< the parameters' names of rings 1..n, outermost first
  std::vector<Extreme> ring_torques;    ///< per ring, N·m: the signed torque of largest |M_k| and its time
  std::array<LegLengthRange, 6> leg_lengths{};
  std::optional<params::LegLimits> limits;  ///< from the parameters
  std::vector<LimitViolation> violations;   ///< ordered by leg, then time
  std::optional<GimbalApproach> gimbal;     ///< only for three rings (fewer have no gimbal singularity)
  LegConditioning conditioning;
  CouplingEffect coupling;
  NonFiniteSamples non_finite;              ///< extremes skip nothing: with count > 0 they may be NaN
  std::optional<TrackingSummary> tracking;  ///< set for a run with tracking errors: the last section
};

/// The report of `samples` (as from sample_motion). Recomputes the leg forces with ref::inverse_dynamics
/// under Coupling::Full and Coupling::PaperNeglected at every sample, the costly part, during which
/// `progress` (may be empty) is called now and then with (samples done, samples in total).
Report compute_report(const params::Params& params, std::span<const Sample> samples, const ReportContext& context,
                      const ProgressFunction& progress = {});

/// Runs of consecutive samples outside `limits`, per leg (exposed for tests).
std::vector<LimitViolation> find_limit_violations(std::span<const Sample> samples, const params::LegLimits& limits);

/// The report as markdown, units on every number, the tracking section last when there is one; the same
/// text goes to stdout and DIR/report.md.
std::string format_report(const Report& report);

}  // namespace flightsim
