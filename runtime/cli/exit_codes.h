// Process exit statuses of the flightsim CLI (INTERFACE.md: "Exit status").
#pragma once

namespace flightsim::cli {

/// Success: the result is on stdout.
inline constexpr int kExitOk = 0;
/// An unexpected exception escaped a command: a bug in flightsim, never a user error.
inline constexpr int kExitInternalError = 1;
/// Bad usage or bad input (command line, vector argument or parameter file); nothing on stdout.
inline constexpr int kExitBadInput = 2;
/// Numerical failure (FK not converged, singular leg Jacobian, pose outside the leg
/// limits, non-finite result); the reason is on stderr and nothing on stdout.
inline constexpr int kExitNumericalFailure = 3;

}  // namespace flightsim::cli
