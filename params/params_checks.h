// Physical validity checks behind parse_params: inertia tensors and the hexagon geometry.
// Each check returns the reason a value is invalid (empty when it is valid), so the JSON reader can
// prefix the key path; they never throw.
#pragma once

#include <string>

#include "params/params.h"

namespace flightsim::params {

/// Shortest text that reads back as exactly `value` (std::to_chars), e.g. "0.9", "-1", "1e+300".
std::string format_number(double value);

/// Why `inertia` is not the inertia tensor of a rigid body, or "" if it is: the symmetric tensor
/// must be positive definite and its principal moments must satisfy the triangle inequality
/// I_a <= I_b + I_c (equality, a flat plate, is allowed within a relative kTriangleTolerance).
std::string inertia_problem(const InertiaEntries& inertia);

/// Relative slack of the triangle inequality, scaled by the trace: a few ulps of the eigen solver.
inline constexpr double kTriangleTolerance = 1e-12;

/// Why the hexagons (n1, m1) and (n2, m2) with home height h give a degenerate mechanism, or "".
/// Preconditions: all lengths positive and finite. Degenerate means the six home-pose leg wrenches
/// (s_i ; a_i × s_i / r_a), r_a the platform circumradius, span less than six dimensions numerically:
/// σ_min/σ_max < kDegenerateGeometryRatio. That happens e.g. when the platform hexagon is a scaled copy
/// of the base hexagon (n1·n2 = m1·m2: every leg's plane contains the z axis, nothing resists yaw).
std::string geometry_problem(double n1, double m1, double n2, double m2, double h);

/// Singular-value ratio below which the home pose counts as singular: about √eps, i.e. half of the
/// double precision digits of every leg force would already be lost to conditioning.
inline constexpr double kDegenerateGeometryRatio = 1e-8;

}  // namespace flightsim::params
