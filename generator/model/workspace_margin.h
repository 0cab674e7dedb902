// flightsim::model - the smallest normalised margin to the workspace limits of MODEL.md "Workspace"
// and which limit it is, as branch-free expressions (the generated workspace_margin).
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

/// The smallest margin over the limits `limits` states (a runtime input of 0 leaves its limit out, and
/// leg pairs with a common hinge point, closer than 1e-9 m, never take part).
WorkspaceMargin workspace_margin(sym::Graph& g, const ModelParameters& p, const LimitParameters& limits,
                                 const Coordinates& c, const Legs& legs);

}  // namespace flightsim::model
