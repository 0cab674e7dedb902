// Forward-kinematics algorithms over any implementation of L(q) and ∂L/∂q, so that the reference
// and the generated engine run the same iteration and differ only in the functions they evaluate.
#pragma once

#include <functional>

#include "runtime/reference/reference.h"

namespace flightsim::ref {

/// L(pose) (m) and ∂L/∂(q1..q6) of one engine.
struct LegModel {
  std::function<Vec6(const Vec6&)> lengths;
  std::function<Mat6(const Vec6&)> jacobian;
};

/// The reference's own L and ∂L/∂q for `mech` (the model holds a copy of it).
LegModel reference_leg_model(const Mechanism& mech);

/// Plain Newton–Raphson from `guess` (the contract of ref::forward_kinematics).
FkResult newton_forward_kinematics(const LegModel& model, const Vec6& legs, const Vec6& guess, int max_iterations,
                                   double tolerance);

/// Limits of the continuation. The defaults are what `flightsim fk` uses (README "fk").
struct ContinuationLimits {
  double tolerance = 1e-12;           ///< final max_i |L_i − legs_i| (m)
  int max_iterations = 500;           ///< Newton steps in all, failed attempts included
  int corrector_iterations = 8;       ///< Newton steps allowed for one stretch of the path
  double contraction = 0.5;           ///< each corrector step must at least halve the residual
  double min_fraction = 1.0 / 65536;  ///< shortest stretch of the path, as a fraction of all of it
};

/// Continuation along the straight path of leg lengths from L(guess) to `legs`: the pose the machine
/// reaches from `guess` when its legs move in proportion. Each stretch is corrected by Newton steps that
/// must contract (so an iterate cannot jump to another solution branch); a stretch that fails is
/// halved, a success doubles the next one. With the guess close to the solution this is plain Newton
/// (one stretch). Stops at a singular ∂L/∂q, a non-finite residual, a stretch below min_fraction
/// (reported as not converged) or after max_iterations steps. `pose` is the last accepted iterate.
FkResult continuation_forward_kinematics(const LegModel& model, const Vec6& legs, const Vec6& guess,
                                         const ContinuationLimits& limits = {});

/// Forward kinematics of the machine: the continuation from `guess`, its pose made canonical
/// (canonical_pose) and that pose's assembly-mode margins. Both engines are judged by these reference
/// margins, so that they refuse the same answers.
struct MachineFkResult {
  FkResult fk;
  AssemblyModeMargins margins;  ///< of fk.pose (meaningful when fk.converged)
  /// Converged, and inside the machine's assembly mode: the pose is an answer.
  bool answered() const { return fk.converged && margins.min() > 0; }
};

MachineFkResult machine_forward_kinematics(const Mechanism& mech, const LegModel& model, const Vec6& legs,
                                           const Vec6& guess, const ContinuationLimits& limits = {});

}  // namespace flightsim::ref
