// Smooth test motions with analytic q̇ and q̈: MODEL.md's paper scenario and a brisk motion in which
// every coordinate moves, for checks along a trajectory (power balance, finite differences in time).
#pragma once

#include <cmath>
#include <numbers>

#include "support/random_state.h"

namespace flightsim::test_support {

/// q_j(t) = amplitude_j sin(rate_j t + phase_j) with its exact first and second derivatives.
struct SineMotion {
  params::Vec9 amplitude = params::Vec9::Zero();  ///< m or rad
  params::Vec9 rate = params::Vec9::Zero();       ///< rad/s (angular frequency)
  params::Vec9 phase = params::Vec9::Zero();      ///< rad

  /// State at time t (s).
  State operator()(double t) const {
    State s;
    for (int j = 0; j < 9; ++j) {
      const double angle = rate[j] * t + phase[j];
      s.q[j] = amplitude[j] * std::sin(angle);
      s.qd[j] = amplitude[j] * rate[j] * std::cos(angle);
      s.qdd[j] = -amplitude[j] * rate[j] * rate[j] * std::sin(angle);
    }
    return s;
  }
};

/// MODEL.md "The paper's scenario" (t from 0 to kPaperDuration s): platform sines of period 50 s, rings of 4 s.
inline SineMotion paper_scenario() {
  const double slow = std::numbers::pi / 25, fast = std::numbers::pi / 2;
  SineMotion m;
  m.amplitude << 0.080, 0.040, 0.060, 0.1, 0.2, 0.0, 0.5, 0.5, 0.3;
  m.rate << slow, slow, slow, slow, slow, slow, fast, fast, fast;
  return m;
}

inline constexpr double kPaperDuration = 50.0;  // s

/// Every coordinate moving at 0.7–1.9 rad/s, the pose inside pose_box(), rings through large angles.
/// Its highest frequency, 1.9 rad/s, bounds the time derivatives the finite-difference tests rely on.
inline SineMotion brisk_motion() {
  SineMotion m;
  m.amplitude << 0.07, 0.05, 0.06, 0.2, 0.15, 0.22, 2.0, 1.2, 3.0;
  m.rate << 0.9, 1.3, 0.7, 1.1, 1.7, 1.4, 0.8, 1.9, 1.5;
  m.phase << 0.1, 0.7, 1.3, 0.4, 2.1, 0.9, 0.3, 1.7, 2.5;
  return m;
}

inline constexpr double kBriskMaxRate = 1.9;  // rad/s, the largest of brisk_motion().rate

}  // namespace flightsim::test_support
