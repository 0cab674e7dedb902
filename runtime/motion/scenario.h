// Motion - the built-in motions ("paper", "spin") with analytic velocities and accelerations.
//
// paper (MODEL.md "The paper's scenario"): slow sines of period 50 s on the platform (q1..q5, q6 = 0)
// and fast sines of period 4 s on the rings (q7..q9). Default duration 50 s; defined for any t.
//
// spin: shows the turntable's point, continuous 360° turns, one ring at a time and then all together
// while the platform translates. Every coordinate follows waypoints joined by quintic smoothsteps
// s(u) = 10u³ − 15u⁴ + 6u⁵ (s' = s'' = 0 at both ends), so q, q̇, q̈ are continuous everywhere (C²)
// and the motion starts and ends at rest. Default duration 60 s; after 60 s it holds the last pose.
//
//   t (s)      outer q7       middle q8               inner q9       platform q1, q2, q3 (m)
//   0 – 12     0 → 2π         0                       0              home
//   12 – 24    2π             0 → 85° (t=18) → 0      0              home
//   24 – 36    2π             0                       0 → 2π         home
//   36 – 60    2π → 4π        0 → −40° (t=48) → 0     2π → 4π        q1: 0 → 0.06 (42) → −0.06 (54) → 0
//                                                                    q2: 0 → 0.05 (48) → 0
//                                                                    q3: 0 → 0.05 (42) → −0.05 (54) → 0
//   q4 = q5 = q6 = 0 throughout.
// So |q7| and |q9| reach 4π, and q8 passes close to the gimbal singularity ±90° exactly once
// (85° at t = 18 s, |cos q8| = 0.087) without crossing it. A smoothstep over Δ in T seconds peaks at
// 1.875 Δ/T in rate and 5.77 Δ/T² in acceleration: 0.98 rad/s and 0.25 rad/s² for a turn in 12 s.
// The ±6 cm translations keep the default legs (1.14 m at home) far inside 0.90 – 1.40 m.
#pragma once

#include <string_view>

#include "runtime/motion/motion.h"

namespace flightsim {

/// Default durations of the built-in scenarios, s.
inline constexpr double kPaperDuration = 50.0;
inline constexpr double kSpinDuration = 60.0;

/// MODEL.md "The paper's scenario" at time t (s): q, q̇, q̈ from the analytic derivatives of the sines.
MotionState paper_motion(double t);

/// The spin profile of this file's header at time t (s); for t < 0 or t > 60 s it holds the end pose.
MotionState spin_motion(double t);

/// The paper scenario as a Motion (label "paper scenario", default 50 s, no maximum duration).
Motion paper_scenario();

/// The spin scenario as a Motion (label "spin scenario", default 60 s, no maximum: it rests after 60 s).
Motion spin_scenario();

/// A built-in scenario (nine coordinates) for a machine with `coordinates` = 6 + n of them: the pose
/// and the first n ring motions, in order (MODEL.md "General mechanisms"); n = 0 drives the pose only.
Motion for_coordinates(Motion motion, int coordinates);

/// The built-in scenario called `name` ("paper" or "spin"), for the three-ring machine (for_coordinates
/// restricts it).
/// Throws params::InputError naming --scenario and the accepted names for anything else.
Motion builtin_scenario(std::string_view name);

}  // namespace flightsim
