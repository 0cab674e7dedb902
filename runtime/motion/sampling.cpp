// Motion - sampling grid validation, the sample of a state, the inverse-dynamics sampling loop.
#include "runtime/motion/sampling.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "params/params.h"
#include "runtime/batch/workers.h"

namespace flightsim {
namespace {
constexpr double kIntegerTolerance = 1e-9;  // relative: absorbs decimal inputs like 0.07 s × 100 Hz
// Samples per batch of solver queries (and between progress callbacks): enough that handing a batch to
// the worker threads costs little next to the work, few enough for a steady progress display.
constexpr std::size_t kSamplesPerBatch = 8192;

// Appends samples first .. first + count - 1 of `grid`: the motion state by state, then the solver's
// inverse dynamics, leg lengths and leg rates as batches (SIMD lanes and threads for the generated engine).
void append_samples(const Solver& solver, const MotionFunction& motion, const SampleGrid& grid, std::size_t first,
                    std::size_t count, const batch::Options& options, std::vector<Sample>& samples) {
  std::vector<params::VecQ> q(count), qd(count), qdd(count);
  std::vector<params::Vec6> poses(count), pose_rates(count);
  for (std::size_t k = 0; k < count; ++k) {
    MotionState state = motion(grid.time(first + k));
    poses[k] = state.q.head<6>();
    pose_rates[k] = state.qd.head<6>();
    q[k] = std::move(state.q);
    qd[k] = std::move(state.qd);
    qdd[k] = std::move(state.qdd);
  }
  std::vector<params::Efforts> efforts(count);
  std::vector<params::Vec6> lengths(count), leg_rates(count);
  solver.inverse_dynamics(q, qd, qdd, efforts, options);
  solver.leg_lengths(poses, lengths, options);
  solver.leg_rates(poses, pose_rates, leg_rates, options);
  for (std::size_t k = 0; k < count; ++k) {
    Sample& sample = samples.emplace_back();
    sample.t = grid.time(first + k);
    sample.q = q[k];
    sample.qd = qd[k];
    sample.qdd = qdd[k];
    sample.L = lengths[k];
    sample.Ld = leg_rates[k];
    sample.F = efforts[k].F;
    sample.M = efforts[k].M;
  }
}

}  // namespace

SampleGrid make_sample_grid(double duration, double rate) {
  if (!std::isfinite(rate) || !(rate > 0.0))
    throw params::InputError(fmt::format("--rate: must be a positive finite number of Hz, got {}", rate));
  if (!std::isfinite(duration) || !(duration > 0.0))
    throw params::InputError(fmt::format("--duration: must be a positive finite number of seconds, got {}", duration));
  const double intervals = duration * rate;
  const double rounded = std::round(intervals);
  if (std::abs(intervals - rounded) > kIntegerTolerance * std::max(1.0, rounded) || rounded < 1.0)
    throw params::InputError(fmt::format(
        "--duration/--rate: duration × rate = {} s × {} Hz = {} is not a whole number of sample intervals, so "
        "samples at t = k/rate cannot end at the duration; choose e.g. --duration {}",
        duration, rate, intervals, std::max(1.0, rounded) / rate));
  if (rounded + 1.0 > static_cast<double>(kMaxSamples))
    throw params::InputError(fmt::format("--duration/--rate: {} s at {} Hz gives {} samples; at most {} are allowed",
                                         duration, rate, rounded + 1.0, kMaxSamples));
  return {rate, static_cast<std::size_t>(rounded) + 1};
}

Sample make_sample(const Solver& solver, double t, const MotionState& state, const params::Efforts& efforts) {
  Sample sample;
  sample.t = t;
  sample.q = state.q;
  sample.qd = state.qd;
  sample.qdd = state.qdd;
  const params::Vec6 pose = state.q.head<6>();
  const params::Vec6 pose_rate = state.qd.head<6>();
  sample.L = solver.leg_lengths(pose);
  sample.Ld = solver.leg_rates(pose, pose_rate);
  sample.F = efforts.F;
  sample.M = efforts.M;
  return sample;
}

Sample evaluate_sample(const Solver& solver, double t, const MotionState& state) {
  return make_sample(solver, t, state, solver.inverse_dynamics(state.q, state.qd, state.qdd));
}

std::vector<Sample> sample_motion(const Solver& solver, const MotionFunction& motion, const SampleGrid& grid,
                                  const ProgressFunction& progress) {
  std::vector<Sample> samples;
  samples.reserve(grid.count);
  batch::Workers workers;  // one set of threads for every batch of the run
  const batch::Options options{0, &workers};
  for (std::size_t first = 0; first < grid.count; first += kSamplesPerBatch) {
    if (progress) progress(first, grid.count);
    append_samples(solver, motion, grid, first, std::min(kSamplesPerBatch, grid.count - first), options, samples);
  }
  if (progress) progress(grid.count, grid.count);
  return samples;
}

}  // namespace flightsim
