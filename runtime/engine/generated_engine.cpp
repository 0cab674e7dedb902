// Adapter from params::Params / ref:: value types to the generated parameterized solver.
#include "runtime/engine/generated_engine.h"

#include "flightsim/solver.hpp"
#include "runtime/engine/generated_params.h"

namespace flightsim::generated_engine {

params::Vec6 leg_lengths(const params::Params& p, const params::Vec6& pose) { return gen::leg_lengths(to_generated<double>(p), pose); }

params::Mat6 leg_jacobian(const params::Params& p, const params::Vec6& pose) { return gen::leg_jacobian(to_generated<double>(p), pose); }

params::Vec6 leg_rates(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate) {
  return gen::leg_rates(to_generated<double>(p), pose, pose_rate);
}

params::Vec6 leg_accelerations(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate,
                            const params::Vec6& pose_acc) {
  return gen::leg_accelerations(to_generated<double>(p), pose, pose_rate, pose_acc);
}

params::Efforts inverse_dynamics(const params::Params& p, const params::Vec9& q, const params::Vec9& qd, const params::Vec9& qdd) {
  params::Efforts efforts;
  params::Vec3 ring_torques;  // the generated solver writes a fixed-size M
  gen::inverse_dynamics(to_generated<double>(p), q, qd, qdd, efforts.F, ring_torques);
  efforts.M = ring_torques;
  return efforts;
}

params::Vec9 forward_dynamics(const params::Params& p, const params::Vec9& q, const params::Vec9& qd, const params::Vec6& F,
                           const params::Vec3& M) {
  return gen::forward_dynamics(to_generated<double>(p), q, qd, F, M);
}

ref::LegModel leg_model(const params::Params& p) {
  const gen::Params<double> params = to_generated<double>(p);
  return {[params](const params::Vec6& pose) -> params::Vec6 { return gen::leg_lengths(params, pose); },
          [params](const params::Vec6& pose) -> params::Mat6 { return gen::leg_jacobian(params, pose); }};
}

}  // namespace flightsim::generated_engine
