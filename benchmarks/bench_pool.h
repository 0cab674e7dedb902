// Benchmarks - the seeded pool of random states every benchmark walks through, in double and float.
// One pool for all variants, so that every variant sees exactly the same inputs in the same order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "params/params.h"

namespace flightsim::bench {

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec6T = Eigen::Matrix<T, 6, 1>;
template <typename T>
using Vec9T = Eigen::Matrix<T, 9, 1>;

/// Number of states in a pool. 1024 states (about 0.4 MB of doubles over all columns) defeat constant
/// folding and value prediction across calls, yet stay in L2, so the walk measures compute, not DRAM.
inline constexpr std::size_t kPoolSize = 1024;

/// Seed of the pool's std::mt19937_64; fixed so that every run benchmarks the same states.
inline constexpr std::uint64_t kPoolSeed = 20240611;

/// One column of states per input kind; element k of every column belongs to state k.
template <typename T>
struct States {
  std::vector<Vec6T<T>> pose;       ///< q1..q6 (m, rad), inside the workspace of the FK claim
  std::vector<Vec6T<T>> pose_rate;  ///< qd1..qd6 (m/s, rad/s)
  std::vector<Vec6T<T>> legs;       ///< leg lengths of `pose` (m), the forward-kinematics input
  std::vector<Vec9T<T>> q;          ///< q1..q9: pose, then ring angles (rad)
  std::vector<Vec9T<T>> qd;         ///< q̇ (m/s, rad/s)
  std::vector<Vec9T<T>> qdd;        ///< q̈ (m/s², rad/s²)
  std::vector<Vec6T<T>> forces;     ///< leg forces F (N) that produce qdd at (q, qd)
  std::vector<Vec3T<T>> torques;    ///< ring torques M (N m) that produce qdd at (q, qd)
};

/// The same states in double and (rounded) in float, plus the parameters they were built with.
struct Pool {
  params::Params params;
  States<double> d;
  States<float> f;
};

/// `size` states from std::mt19937_64(seed): |q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..q6| <= 0.25 rad
/// (the workspace in which the generated fixed-step forward kinematics converges), ring angles uniform
/// in [-pi, pi), rates and accelerations ~ N(0, 1). Legs, forces and torques come from the reference
/// model (ref::leg_lengths, ref::inverse_dynamics) with `params`, so they are consistent with the state.
Pool make_pool(const params::Params& params, std::size_t size = kPoolSize, std::uint64_t seed = kPoolSeed);

}  // namespace flightsim::bench
