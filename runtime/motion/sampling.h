// Motion - samples on a uniform time grid, and the inverse-dynamics source: a prescribed motion
// (a built-in scenario or a trajectory file) evaluated at each grid time through the solver.
//
// The closed-loop source (closed_loop.h) fills the same Sample from its integrated state, so every
// output reads one row type whatever produced it.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "runtime/engine/solver.h"
#include "runtime/motion/motion.h"

namespace flightsim {

/// One row of DIR/trajectory.csv: the motion and what the solver computes from it.
struct Sample {
  double t = 0.0;           ///< s
  params::VecQ q, qd, qdd;  ///< MODEL.md coordinates (6 + n): m, rad and their rates
  params::Vec6 L, Ld;       ///< leg lengths (m) and rates (m/s)
  params::Vec6 F;           ///< leg forces, N (> 0 pushes the platform away from the base)
  params::VecM M;           ///< ring torques M1..Mn, N·m
};

/// Samples at t_k = k / rate for k = 0..count-1; the last one is the duration (up to rounding).
struct SampleGrid {
  double rate = 0.0;      ///< Hz, > 0
  std::size_t count = 0;  ///< number of samples = round(duration·rate) + 1 >= 2
  /// Time of sample k in s, computed as k / rate (not k·(1/rate), which drifts).
  double time(std::size_t k) const { return static_cast<double>(k) / rate; }
  double duration() const { return time(count - 1); }
};

/// Upper bound on samples per run, to keep memory (≈ 400 B per sample) and the CSV (≈ 1 kB per row) sane.
inline constexpr std::size_t kMaxSamples = 2'000'000;

/// The grid for `duration` s at `rate` Hz. Throws params::InputError naming --duration / --rate when
/// either is not positive and finite, when duration·rate is not an integer (relative tolerance 1e-9,
/// so that 0.07 s at 100 Hz (7.000000000000001) is accepted and 0.105 s at 100 Hz is not), or the grid would exceed
/// kMaxSamples.
SampleGrid make_sample_grid(double duration, double rate);

/// The sample of `state` under `efforts` at time t: L and L̇ of the pose q1..q6 from the solver's kinematics.
Sample make_sample(const Solver& solver, double t, const MotionState& state, const params::Efforts& efforts);

/// The inverse-dynamics sample: make_sample with the efforts solver.inverse_dynamics(q, q̇, q̈).
Sample evaluate_sample(const Solver& solver, double t, const MotionState& state);

/// Called now and then with (samples done, samples in total); may be empty.
using ProgressFunction = std::function<void(std::size_t done, std::size_t total)>;

/// Evaluates `motion` at every grid time (state by state) and the solver at every state (in batches:
/// SIMD lanes and threads for the generated engine, the values of evaluate_sample).
/// Postcondition: result.size() == grid.count, result[k].t == grid.time(k).
std::vector<Sample> sample_motion(const Solver& solver, const MotionFunction& motion, const SampleGrid& grid,
                                  const ProgressFunction& progress = {});

}  // namespace flightsim
