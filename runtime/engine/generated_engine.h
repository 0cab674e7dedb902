// The generated parameterized solver (generated/flightsim/solver.hpp) behind the Solver facade.
// Kept out of solver.h so that only one translation unit compiles the large generated header.
#pragma once

#include "runtime/params/params.h"
#include "runtime/reference/fk_algorithms.h"
#include "runtime/reference/reference.h"

namespace flightsim::generated_engine {

ref::Vec6 leg_lengths(const ref::Params& p, const ref::Vec6& pose);
ref::Mat6 leg_jacobian(const ref::Params& p, const ref::Vec6& pose);
ref::Vec6 leg_rates(const ref::Params& p, const ref::Vec6& pose, const ref::Vec6& pose_rate);
ref::Vec6 leg_accelerations(const ref::Params& p, const ref::Vec6& pose, const ref::Vec6& pose_rate,
                            const ref::Vec6& pose_acc);
ref::Efforts inverse_dynamics(const ref::Params& p, const ref::Vec9& q, const ref::Vec9& qd, const ref::Vec9& qdd);
ref::Vec9 forward_dynamics(const ref::Params& p, const ref::Vec9& q, const ref::Vec9& qd, const ref::Vec6& F,
                           const ref::Vec3& M);
/// The generated L and dL/dq, for the forward-kinematics iterations of fk_algorithms.h.
ref::LegModel leg_model(const ref::Params& p);

}  // namespace flightsim::generated_engine
