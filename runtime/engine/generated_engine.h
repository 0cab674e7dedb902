// The generated parameterized solvers behind the Solver facade: one compiled variant per ring count,
// chosen by the file's number of rings. Kept out of solver.h so that only the variants' translation
// units compile the large generated headers.
#pragma once

#include "params/params.h"
#include "runtime/reference/fk_algorithms.h"
#include "runtime/reference/reference.h"

namespace flightsim::generated_engine {

/// Throws params::InputError when no generated solver for p's ring count is compiled in (never
/// answers through the reference instead). Sizes as ref::: q of 6 + n, M of n.
void require_variant(const params::Params& p);

params::Vec6 leg_lengths(const params::Params& p, const params::Vec6& pose);
params::Mat6 leg_jacobian(const params::Params& p, const params::Vec6& pose);
params::Vec6 leg_rates(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate);
params::Vec6 leg_accelerations(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate,
                               const params::Vec6& pose_acc);
params::Efforts inverse_dynamics(const params::Params& p, const params::VecQ& q, const params::VecQ& qd,
                                 const params::VecQ& qdd);
params::VecQ forward_dynamics(const params::Params& p, const params::VecQ& q, const params::VecQ& qd,
                              const params::Vec6& F, const params::VecM& M);
/// The generated L and dL/dq, for the forward-kinematics iterations of fk_algorithms.h.
ref::LegModel leg_model(const params::Params& p);
/// det W of the ring axes at q: the generated function for three rings, 1 for fewer.
double gimbal_determinant(const params::Params& p, const params::VecQ& q);

}  // namespace flightsim::generated_engine
