// Seeded generators of valid states and valid parameter sets for the cross-check tests, and the text
// a failing check prints (INFO) so that the case can be replayed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "params/params.h"
#include "runtime/reference/reference.h"

namespace flightsim::test_support {

/// q, q̇, q̈ (9 each; m, rad and their time derivatives) at one instant.
struct State {
  params::Vec9 q = params::Vec9::Zero();
  params::Vec9 qd = params::Vec9::Zero();
  params::Vec9 qdd = params::Vec9::Zero();
};

/// Half-widths of the workspace box of q1..q6 (m, m, m, rad, rad, rad) the tests sample from.
inline params::Vec6 pose_box() {
  params::Vec6 bound;
  bound << 0.1, 0.1, 0.08, 0.25, 0.25, 0.25;
  return bound;
}

/// Ring angles q7..q9 are drawn from [-kRingAngleBound, kRingAngleBound] rad (two full turns).
inline constexpr double kRingAngleBound = 2 * std::numbers::pi;
/// Rates and accelerations are drawn from U(-kRateBound, kRateBound) (SI units of q̇, q̈).
inline constexpr double kRateBound = 2.0;

/// Reproducible stream of random states and parameter sets. The uniform variates are built from the raw
/// 64-bit mt19937_64 output (whose sequence the standard fixes), not from std::uniform_real_distribution
/// (whose algorithm is implementation-defined), so a seed means the same cases on every platform.
class RandomStates {
 public:
  explicit RandomStates(std::uint64_t seed) : seed_(seed), engine_(seed) {}

  /// The seed this stream started from (print it with every failure).
  std::uint64_t seed() const { return seed_; }

  /// U(lo, hi).
  double uniform(double lo, double hi) {
    const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1), 53 random bits
    return lo + (hi - lo) * unit;
  }

  /// A pose q1..q6 uniformly in the box pose_box().
  params::Vec6 pose() {
    const params::Vec6 bound = pose_box();
    params::Vec6 out;
    for (int j = 0; j < 6; ++j) out[j] = uniform(-bound[j], bound[j]);
    return out;
  }

  /// A pose in the box, ring angles in ±kRingAngleBound, rates and accelerations U(±kRateBound).
  State state() { return state_at(pose()); }

  /// The same at a given pose: ring angles, rates and accelerations drawn as state() draws them.
  State state_at(const params::Vec6& pose) {
    State s;
    s.q.head<6>() = pose;
    for (int j = 6; j < 9; ++j) s.q[j] = uniform(-kRingAngleBound, kRingAngleBound);
    for (int j = 0; j < 9; ++j) s.qd[j] = uniform(-kRateBound, kRateBound);
    for (int j = 0; j < 9; ++j) s.qdd[j] = uniform(-kRateBound, kRateBound);
    return s;
  }

  /// A valid parameter set (parse_params accepts it) that differs from the defaults in every value:
  /// geometry within about ±20 % of MODEL.md's, every inertia a rotated principal tensor (so all three
  /// off-diagonal entries are non-zero), and a centre offset with all three components non-zero.
  params::Params params() {
    // n1·n2 >= 0.96 m² stays far from the degenerate n1·n2 = m1·m2 <= 0.12 m² (params_checks.h).
    const double n1 = uniform(0.8, 1.0), m1 = uniform(0.15, 0.3), n2 = uniform(1.2, 1.4), m2 = uniform(0.2, 0.35);
    params::Params p = params::with_hexagon(params::default_params(), {n1, m1, n2, m2});
    p.h = uniform(0.9, 1.1);
    p.gravity = uniform(9.7, 9.9);
    p.platform->mass = uniform(60, 100);
    p.platform->inertia = inertia(8, 24);
    p.center_offset = {signed_magnitude(0.01, 0.05), signed_magnitude(0.01, 0.05), uniform(0.05, 0.2)};
    const double ring_masses[3][2] = {{30, 50}, {20, 40}, {80, 120}};
    for (std::size_t k = 0; k < 3; ++k) {
      p.rings[k].mass = uniform(ring_masses[k][0], ring_masses[k][1]);
      p.rings[k].inertia = inertia(5, 15);
    }
    return p;
  }

 private:
  // ±U(lo, hi): bounded away from zero.
  double signed_magnitude(double lo, double hi) {
    const double magnitude = uniform(lo, hi);
    return uniform(0, 1) < 0.5 ? -magnitude : magnitude;
  }

  // Q diag(I1, I2, I3) Qᵀ with I1, I2 ~ U(lo, hi) and I3 inside the triangle inequality with a 10 %
  // margin (so the validator's eigenvalue rounding cannot reject it), Q a random rotation.
  params::InertiaEntries inertia(double lo, double hi) {
    const double i1 = uniform(lo, hi), i2 = uniform(lo, hi);
    const double i3_lo = std::abs(i1 - i2) + 0.1 * std::min(i1, i2), i3_hi = 0.9 * (i1 + i2);
    const double i3 = uniform(i3_lo, i3_hi);
    Eigen::Quaterniond rotation(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    rotation.normalize();
    const params::Mat3 q = rotation.toRotationMatrix();
    const params::Mat3 tensor = q * params::Vec3(i1, i2, i3).asDiagonal() * q.transpose();
    return {tensor(0, 0), tensor(1, 1), tensor(2, 2), tensor(0, 1), tensor(0, 2), tensor(1, 2)};
  }

  std::uint64_t seed_;
  std::mt19937_64 engine_;
};

/// Full-precision text of a state (for INFO on failure).
inline std::string describe(const State& s) {
  std::ostringstream out;
  out.precision(17);
  const Eigen::IOFormat row(Eigen::FullPrecision, Eigen::DontAlignCols, ", ", ", ", "", "", "[", "]");
  out << "q = " << s.q.transpose().format(row) << "\nqd = " << s.qd.transpose().format(row)
      << "\nqdd = " << s.qdd.transpose().format(row);
  return out.str();
}

/// The parameter file of `params` (round-trip precision), for INFO on failure.
inline std::string describe(const params::Params& params) { return params::to_json_text(params); }

}  // namespace flightsim::test_support
