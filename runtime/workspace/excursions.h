// Single-DOF excursions from home (MODEL.md "Workspace"): how far each pose coordinate alone can move
// in each direction with every stated limit holding all the way, and which limit stops it.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "runtime/workspace/limits.h"

namespace flightsim::workspace {

/// Bisection stops when the bracket of the first violation is this narrow (m or rad).
inline constexpr double kExcursionTolerance = 1e-5;

/// How far one coordinate gets in one direction.
struct Excursion {
  double value = 0;   ///< signed q_j (m or rad) of the last pose known to satisfy every limit
  int index = -1;     ///< the limit that stops it (Limits indices), -1 when the cap is reached
  std::string limit;  ///< its name (Limits::describe at the first violating pose), "none" at the cap
};

/// Both directions of coordinate q_j.
struct CoordinateExcursion {
  Excursion min;  ///< towards negative q_j (value <= 0)
  Excursion max;  ///< towards positive q_j (value >= 0)
};

/// Thrown when home itself violates a stated limit: no excursion starts there. what() names the limit.
class HomeOutsideLimits : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The cap of coordinate j (0-based): |q_j| <= leg_max for the translations j = 0..2, π for the
/// rotations j = 3..5.
double excursion_cap(const params::LegLimits& limits, int j);

/// q1..q6 in both directions: the other coordinates stay at home, q_j is checked at equal steps of at
/// most `resolution` (m for translations, rad for rotations) up to the cap, and the first violating
/// step is narrowed down by bisection to kExcursionTolerance; the result is the bracket's inside end
/// (so every checked pose up to it holds), the limit the one smallest at its outside end. Reaching the
/// cap without a violation reports the cap and "none". Throws params::InputError for a resolution
/// that is not a positive finite number, HomeOutsideLimits when home violates a limit.
std::array<CoordinateExcursion, 6> single_dof_excursions(const Limits& limits, double resolution);

}  // namespace flightsim::workspace
