// flightsim::sym - geometric measures written without branches and without acos/atan (only +, *, /,
// sqrt, copysign), for the workspace limits of generated firmware code.
#pragma once

#include "generator/sym/matrix.h"

namespace flightsim::sym {

/// Halvings of the angle before the series in angle_between: the angle is then at most pi / 16.
inline constexpr int kAngleHalvings = 4;
/// Terms of the arcsine series x + x^3/6 + ... used at |x| <= sin(pi / 16): the first term left out is
/// below 2e-18 relative, so the series is exact to double rounding.
inline constexpr int kArcsineTerms = 11;

/// The angle in [0, pi] between unit vectors u and n, as acos(u . n) but accurate at 0 and pi too:
/// sin and cos of its half are |u - n| / 2 and |u + n| / 2, kAngleHalvings - 1 more half-angle steps
/// bring it below pi / 16, where the arcsine series takes over.
Expr angle_between(const Vector3& u, const Vector3& n);

/// Squared distance between the segments [p, p + u] and [q, q + v]: the smallest of five candidate
/// point pairs, each on both segments (so never below the true distance), one of which is the closest
/// pair: the stationary pair of the two lines with its parameters clamped (the closest pair when it
/// lies inside both segments) and each end point with its clamped projection onto the other segment
/// (a closest pair has an end point otherwise, parallel segments included). `inv_uu` = 1 / |u|^2 and
/// `inv_vv` = 1 / |v|^2 (shared between the pairs of one segment).
Expr segment_distance_squared(const Vector3& p, const Vector3& u, const Expr& inv_uu, const Vector3& q,
                              const Vector3& v, const Expr& inv_vv);

/// Fixed cyclic sweeps of one-sided (Hestenes) Jacobi rotations: the rows of a 6x6 matrix become
/// orthogonal, their norms then being its singular values. Six sweeps reach rounding level (the
/// residual is measured in tests/generated/workspace_margin_test.cpp).
inline constexpr int kJacobiSweeps = 6;

/// The rows of `m` after kJacobiSweeps sweeps (an orthogonal transform of m from the right: the same
/// singular values, mutually orthogonal rows).
Matrix<6, 6> orthogonalised_rows(const Matrix<6, 6>& m);

/// sigma_min / sigma_max of `m` = 1 / condition number, from orthogonalised_rows: finite (0) where m is
/// singular.
Expr inverse_condition(const Matrix<6, 6>& m);

}  // namespace flightsim::sym
