// The generated parameterized solver (generated/flightsim/solver.hpp) behind the Solver facade.
// Kept out of solver.h so that only one translation unit compiles the large generated header.
#pragma once

#include "params/params.h"
#include "runtime/reference/fk_algorithms.h"
#include "runtime/reference/reference.h"

namespace flightsim::generated_engine {

params::Vec6 leg_lengths(const params::Params& p, const params::Vec6& pose);
params::Mat6 leg_jacobian(const params::Params& p, const params::Vec6& pose);
params::Vec6 leg_rates(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate);
params::Vec6 leg_accelerations(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate,
                            const params::Vec6& pose_acc);
params::Efforts inverse_dynamics(const params::Params& p, const params::Vec9& q, const params::Vec9& qd, const params::Vec9& qdd);
params::Vec9 forward_dynamics(const params::Params& p, const params::Vec9& q, const params::Vec9& qd, const params::Vec6& F,
                           const params::Vec3& M);
/// The generated L and dL/dq, for the forward-kinematics iterations of fk_algorithms.h.
ref::LegModel leg_model(const params::Params& p);

}  // namespace flightsim::generated_engine
