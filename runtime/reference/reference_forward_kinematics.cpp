// Reference forward kinematics: Newton–Raphson on L(q) − L_measured with the analytic ∂L/∂q
// (MODEL.md "Kinematics", forward kinematics), through the engine-neutral iteration of fk_algorithms.h.
#include "runtime/reference/fk_algorithms.h"
#include "runtime/reference/reference.h"

namespace flightsim::ref {

LegModel reference_leg_model(const Mechanism& mech) {
  return {[mech](const Vec6& pose) { return leg_lengths(mech, pose); },
          [mech](const Vec6& pose) { return leg_jacobian(mech, pose); }};
}

FkResult forward_kinematics(const Mechanism& mech, const Vec6& legs, const Vec6& guess, int max_iterations,
                            double tolerance) {
  return newton_forward_kinematics(reference_leg_model(mech), legs, guess, max_iterations, tolerance);
}

}  // namespace flightsim::ref
