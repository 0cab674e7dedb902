// flightsim::model - the smallest normalised margin to the workspace limits of MODEL.md "Workspace"
// and which limit it is, and the homogeneous conditioning they include, as branch-free expressions (the
// generated workspace_margin and inverse_condition).
#pragma once

#include "generator/model/coordinates.h"
#include "generator/model/kinematics.h"
#include "generator/model/parameters.h"

namespace flightsim::model {

/// Limit indices (shared with runtime/workspace): legs 0..5, base joints 6..11, platform joints 12..17,
/// leg pairs (i, j), i < j, in lexicographic order 18..32, the condition number 33.
inline constexpr int kLegLimit = 0, kBaseJointLimit = 6, kPlatformJointLimit = 12, kLegPairLimit = 18,
                     kConditionLimit = 33;

struct WorkspaceMargin {
  sym::Expr margin;  ///< >= 0 inside every stated limit
  sym::Expr limit;   ///< index of the smallest margin (an exact integer)
};

/// 1 / κ, MODEL.md's homogeneous condition number inverted: sigma_min / sigma_max of the scaled twist
/// Jacobian, rows (s_i, (R_P a_i x s_i) / l) with l the mean |a_i|, after sym::kJacobiSweeps sweeps of
/// one-sided Jacobi; finite everywhere, 0 at a singularity. The same nodes as workspace_margin's
/// condition limit (the graph shares them).
sym::Expr inverse_condition(sym::Graph& g, const ModelParameters& p, const Legs& legs);

/// The smallest margin over the limits `limits` states (a runtime input of 0 leaves its limit out, and
/// leg pairs with a common hinge point, closer than 1e-9 m, never take part).
WorkspaceMargin workspace_margin(sym::Graph& g, const ModelParameters& p, const LimitParameters& limits,
                                 const Coordinates& c, const Legs& legs);

}  // namespace flightsim::model
