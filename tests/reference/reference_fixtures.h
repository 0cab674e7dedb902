// Shared fixtures of the reference tests: trajectories with analytic derivatives, a second parameter
// set, seeded random states and a central-difference helper.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include "params/params.h"
#include "runtime/reference/reference.h"

namespace flightsim::ref::testing {

/// q, q̇, q̈ at one instant.
struct State {
  Vec9 q = Vec9::Zero(), qd = Vec9::Zero(), qdd = Vec9::Zero();
};

/// Σ_j amplitude_j sin(rate_j t + phase_j) per coordinate, with exact derivatives.
inline State sine_state(const Vec9& amplitude, const Vec9& rate, const Vec9& phase, double t) {
  State s;
  for (int j = 0; j < 9; ++j) {
    const double angle = rate[j] * t + phase[j];
    s.q[j] = amplitude[j] * std::sin(angle);
    s.qd[j] = amplitude[j] * rate[j] * std::cos(angle);
    s.qdd[j] = -amplitude[j] * rate[j] * rate[j] * std::sin(angle);
  }
  return s;
}

/// MODEL.md "The paper's scenario" (angles in rad, t in s).
inline State paper_scenario(double t) {
  const double slow = std::numbers::pi / 25, fast = std::numbers::pi / 2;
  Vec9 amplitude, rate;
  amplitude << 0.080, 0.040, 0.060, 0.1, 0.2, 0.0, 0.5, 0.5, 0.3;
  rate << slow, slow, slow, slow, slow, slow, fast, fast, fast;
  return sine_state(amplitude, rate, Vec9::Zero(), t);
}

/// A smooth motion in which every coordinate moves (the paper's keeps q6 = 0), with large ring angles.
inline State all_axes_trajectory(double t) {
  Vec9 amplitude, rate, phase;
  amplitude << 0.07, 0.05, 0.06, 0.2, 0.15, 0.25, 2.0, 1.2, 3.0;
  rate << 0.9, 1.3, 0.7, 1.1, 1.7, 1.4, 0.8, 1.9, 1.5;
  phase << 0.1, 0.7, 1.3, 0.4, 2.1, 0.9, 0.3, 1.7, 2.5;
  return sine_state(amplitude, rate, phase, t);
}

/// A valid parameter set that exercises every term MODEL.md's defaults leave at zero:
/// a turntable centre offset and off-diagonal inertias on every body.
inline Params offset_params() {
  Params p = params::default_params();
  p.platform->inertia = {12, 13, 22, 0.8, -0.5, 0.3};
  p.rings[0].inertia = {9, 7, 7.5, 0.4, -0.3, 0.2};
  p.rings[1].inertia = {6, 7, 6.5, -0.2, 0.25, 0.1};
  p.rings[2].inertia = {14, 13, 10, 0.5, 0.3, -0.4};
  p.center_offset = {0.02, -0.03, 0.15};
  return p;
}

/// Both parameter sets, resolved for the reference.
inline std::vector<Mechanism> both_mechanisms() {
  return {mechanism_of(params::default_params()), mechanism_of(offset_params())};
}

/// Seeded random states: |q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..6| <= 0.25 rad, q7..9 any angle,
/// rates and accelerations ~ N(0, 1).
class RandomStates {
 public:
  explicit RandomStates(unsigned seed) : engine_(seed) {}
  Vec6 pose() {
    const double bound[6] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25};
    Vec6 out;
    for (int j = 0; j < 6; ++j) out[j] = std::uniform_real_distribution<double>(-bound[j], bound[j])(engine_);
    return out;
  }
  State state() {
    State s;
    s.q.head<6>() = pose();
    for (int j = 6; j < 9; ++j)
      s.q[j] = std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(engine_);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int j = 0; j < 9; ++j) {
      s.qd[j] = normal(engine_);
      s.qdd[j] = normal(engine_);
    }
    return s;
  }

 private:
  std::mt19937_64 engine_;
};

/// (f(x + h) − f(x − h)) / 2h: error h²/6·|f'''| + O(eps·|f|/h).
template <typename Function>
auto central_difference(const Function& f, double x, double h) {
  if constexpr (std::is_arithmetic_v<decltype(f(x))>) {
    return (f(x + h) - f(x - h)) / (2 * h);
  } else {
    return ((f(x + h) - f(x - h)) / (2 * h)).eval();
  }
}

/// The vector ω of a skew-symmetric matrix [ω]×.
inline Vec3 vee(const Mat3& skew) { return {skew(2, 1), skew(0, 2), skew(1, 0)}; }

}  // namespace flightsim::ref::testing
