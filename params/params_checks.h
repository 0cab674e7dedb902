// Physical validity checks behind parse_params: inertia tensors and the hinge geometry.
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

/// Why legs joining `base` hinge i (in B) to `platform` hinge i (platform frame) give a mechanism whose
/// home pose (A at (0, 0, h), no rotation) is singular, or "". Singular means the six leg wrenches
/// (s_i ; a_i × s_i / ℓ), ℓ the mean |a_i| (MODEL.md "Workspace"), span less than six dimensions
/// numerically: σ_min/σ_max < kDegenerateGeometryRatio. The reason names the singular-value ratio and
/// the legs of the dependent combination (the singular vector of σ_min). Preconditions: finite inputs.
std::string home_singularity_problem(const std::array<Point3, 6>& base, const std::array<Point3, 6>& platform,
                                     double h);

/// Singular-value ratio below which the home pose counts as singular: about √eps, i.e. half of the
/// double precision digits of every leg force would already be lost to conditioning.
inline constexpr double kDegenerateGeometryRatio = 1e-8;

}  // namespace flightsim::params
