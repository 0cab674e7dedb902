// Single-DOF excursions: march out from home in steps of at most the resolution, then bisect the
// first step that leaves the limits.
#include "runtime/workspace/excursions.h"

#include <cmath>
#include <numbers>

#include "params/params_checks.h"

namespace flightsim::workspace {
namespace {

using params::Vec6;

Vec6 along(int j, double value) {
  Vec6 pose = Vec6::Zero();
  pose[j] = value;
  return pose;
}

/// Every stated limit holds (a NaN margin does not).
bool inside(const Limits& limits, const Vec6& pose) { return limits.smallest(pose).margin >= 0.0; }

/// One direction (`sign` = ±1) of coordinate j.
Excursion excursion(const Limits& limits, int j, double sign, double resolution) {
  const double cap = excursion_cap(limits.stated(), j);
  const double steps = std::ceil(cap / resolution);
  const double step = cap / steps;
  double inner = 0.0;  // |q_j| of the last pose inside
  for (double k = 1.0; k <= steps; k += 1.0) {
    const double outer = k == steps ? cap : k * step;
    if (inside(limits, along(j, sign * outer))) {
      inner = outer;
      continue;
    }
    double outside = outer;
    while (outside - inner > kExcursionTolerance) {
      const double middle = 0.5 * (inner + outside);
      (inside(limits, along(j, sign * middle)) ? inner : outside) = middle;
    }
    const Vec6 stop = along(j, sign * outside);
    const LimitMargin stopping = limits.smallest(stop);
    return {sign * inner, stopping.index, limits.describe(stopping, stop)};
  }
  return {sign * cap, -1, "none"};
}

}  // namespace

double excursion_cap(const params::LegLimits& limits, int j) { return j < 3 ? limits.leg_max : std::numbers::pi; }

std::array<CoordinateExcursion, 6> single_dof_excursions(const Limits& limits, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw params::InputError("the resolution must be a positive finite number, got " +
                             params::format_number(resolution));
  }
  const Vec6 home = Vec6::Zero();
  const LimitMargin at_home = limits.smallest(home);
  if (!(at_home.margin >= 0.0)) {
    throw HomeOutsideLimits("home violates a limit: " + limits.describe(at_home, home) + " (normalised margin " +
                            params::format_number(at_home.margin) + ")");
  }
  std::array<CoordinateExcursion, 6> out;
  for (int j = 0; j < 6; ++j)
    out[static_cast<std::size_t>(j)] = {excursion(limits, j, -1.0, resolution), excursion(limits, j, 1.0, resolution)};
  return out;
}

}  // namespace flightsim::workspace
