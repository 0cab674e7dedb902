// Checks leg lengths against the optional leg-length limits of a parameter file (MODEL.md, INTERFACE.md).
#pragma once

#include <optional>
#include <string>

#include "params/params.h"
#include "runtime/reference/reference.h"

namespace flightsim::cli {

/// Describes every leg whose length lies outside `limits` (closed interval [leg_min, leg_max], m).
/// `legs` are the six leg lengths L1..L6 in m, assumed finite.
/// Returns std::nullopt when `limits` is empty or all legs are inside; otherwise one message
/// naming each violating leg (1-based), its length and the limit it crosses, e.g.
/// "leg 2 length 1.52 m > leg_max 1.4 m".
std::optional<std::string> describe_leg_limit_violations(const params::Vec6& legs,
                                                         const std::optional<params::LegLimits>& limits);

}  // namespace flightsim::cli
