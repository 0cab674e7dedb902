// Poses of the default machine's workspace for the forward-kinematics tests: sampling, the mirror image
// through the base plane, and a distance that ignores the angle representation.
#pragma once

#include <algorithm>

#include "runtime/reference/reference.h"
#include "support/random_state.h"

namespace flightsim::test_support {

/// The pose's mirror image through the base plane z = 0 of B (base hinges lie in it): p -> S p and
/// R_P -> S R_P S with S = diag(1, 1, -1), i.e. (q1, q2, -2h - q3, -q4, -q5, q6). Same leg lengths.
inline params::Vec6 mirrored(const params::Params& p, const params::Vec6& pose) {
  params::Vec6 out = pose;
  out[2] = -2 * p.h - pose[2];
  out[3] = -pose[3];
  out[4] = -pose[4];
  return out;
}

/// A pose of the machine's workspace: in a box that contains every pose the default leg limits allow
/// (|q1..q3| <= 0.6 m, |q4..q6| <= 1.2 rad), legs within the limits, inside the assembly mode.
inline params::Vec6 workspace_pose(const params::Params& p, RandomStates& random) {
  const ref::Mechanism mech = ref::mechanism_of(p);  // once, not per candidate: most are rejected
  for (;;) {
    params::Vec6 pose;
    for (int j = 0; j < 6; ++j) pose[j] = j < 3 ? random.uniform(-0.6, 0.6) : random.uniform(-1.2, 1.2);
    const params::Vec6 legs = ref::leg_lengths(mech, pose);
    if (legs.minCoeff() >= p.limits->leg_min && legs.maxCoeff() <= p.limits->leg_max &&
        ref::assembly_mode_margins(mech, pose).min() > 0) {
      return ref::canonical_pose(pose);
    }
  }
}

/// Rotation-matrix and position distance between two poses (angle representations may differ).
inline double pose_distance(const params::Vec6& a, const params::Vec6& b) {
  return std::max((a.head<3>() - b.head<3>()).cwiseAbs().maxCoeff(),
                  (ref::platform_rotation(a) - ref::platform_rotation(b)).cwiseAbs().maxCoeff());
}

}  // namespace flightsim::test_support
