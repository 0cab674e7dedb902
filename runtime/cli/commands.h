// The numeric flightsim commands (ik, fk, id, fd): run one solver call, check it, print JSON.
// Arguments arrive already parsed and validated as input; these functions decide between a
// result (exit 0) and a numerical failure (exit 3). Units are SI (MODEL.md).
#pragma once

#include <ostream>

#include "runtime/engine/solver.h"

namespace flightsim::cli {

/// Newton steps `fk`'s continuation may take in all (README "fk": from home, a workspace pose at
/// condition number 3.9e3 needed 219; near singularities the stretches must be short).
inline constexpr int kFkMaxIterations = 500;
/// Convergence tolerance on the leg-length residual for `fk`, m.
inline constexpr double kFkTolerance = 1e-12;

/// ik: leg lengths of platform pose q1..q6 (m, m, m, rad, rad, rad).
/// Prints {"L": [6 lengths in m]} to `out` and returns kExitOk; returns kExitNumericalFailure
/// (reason on `err`, nothing on `out`) if a length is non-finite or outside the leg limits.
int run_ik(const Solver& solver, const params::Vec6& pose, std::ostream& out, std::ostream& err);

/// fk: the machine's platform pose from six leg lengths (m, each > 0): continuation along the
/// leg-length path from L(guess), angles canonical (ref::canonical_pose).
/// Prints {"pose": [6], "iterations": n, "residual": r (m)} and returns kExitOk; returns
/// kExitNumericalFailure if the legs violate the leg limits, the leg Jacobian is singular,
/// the continuation does not converge within kFkMaxIterations, the result is non-finite, or it
/// lies in another assembly mode ("converged to another assembly mode (...)", no pose printed).
int run_fk(const Solver& solver, const params::Vec6& legs, const params::Vec6& guess, std::ostream& out,
           std::ostream& err);

/// id: leg forces F1..F6 (N, > 0 pushes the platform away from the base) and ring torques
/// M1..Mn (N·m) for state q, q̇, q̈ (6 + n each; m, rad and their rates).
/// Prints {"F": [6], "M": [n]} ("M": [] without rings), plus "warnings": [...] (also on `err`) near a leg or gimbal
/// singularity (runtime/engine/conditioning.h); returns kExitNumericalFailure if q1..q6 put a leg outside the leg
/// limits, the leg Jacobian is numerically singular, or a result is non-finite.
int run_id(const Solver& solver, const params::VecQ& q, const params::VecQ& qd, const params::VecQ& qdd,
           std::ostream& out, std::ostream& err);

/// fd: generalised accelerations q̈ (6 + n) for state q, q̇ under leg forces F (N) and ring torques
/// M (N·m, n of them). Prints {"qdd": [6 + n]} (with "warnings" as for id); returns kExitNumericalFailure if q1..q6
/// put a leg outside the leg limits or a result is non-finite.
int run_fd(const Solver& solver, const params::VecQ& q, const params::VecQ& qd, const params::Vec6& F,
           const params::VecM& M, std::ostream& out, std::ostream& err);

}  // namespace flightsim::cli
