// Adapter from params::Params / ref:: value types to the generated parameterized solver.
#include "runtime/engine/generated_engine.h"

#include "flightsim/solver.hpp"

namespace flightsim::generated_engine {
namespace {

template <int N>
gen::Vec<double, N> vec(const double* values) {
  gen::Vec<double, N> v;
  for (int i = 0; i < N; ++i) v(i) = values[i];
  return v;
}

/// The file's values in the generated Params<double> aggregate (field for field, INTERFACE.md order).
gen::Params<double> to_generated(const params::Params& p) {
  gen::Params<double> g = gen::default_params<double>();
  g.n1 = p.n1;
  g.m1 = p.m1;
  g.n2 = p.n2;
  g.m2 = p.m2;
  g.h = p.h;
  g.gravity = p.gravity;
  g.platform_mass = p.platform_mass;
  g.platform_inertia = vec<6>(p.platform_inertia.data());
  g.center_offset = vec<3>(p.center_offset.data());
  g.outer_mass = p.rings[0].mass;
  g.outer_inertia = vec<6>(p.rings[0].inertia.data());
  g.middle_mass = p.rings[1].mass;
  g.middle_inertia = vec<6>(p.rings[1].inertia.data());
  g.inner_mass = p.rings[2].mass;
  g.inner_inertia = vec<6>(p.rings[2].inertia.data());
  if (p.limits) {
    g.leg_min = p.limits->leg_min;
    g.leg_max = p.limits->leg_max;
  }
  return g;
}

}  // namespace

params::Vec6 leg_lengths(const params::Params& p, const params::Vec6& pose) { return gen::leg_lengths(to_generated(p), pose); }

params::Mat6 leg_jacobian(const params::Params& p, const params::Vec6& pose) { return gen::leg_jacobian(to_generated(p), pose); }

params::Vec6 leg_rates(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate) {
  return gen::leg_rates(to_generated(p), pose, pose_rate);
}

params::Vec6 leg_accelerations(const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate,
                            const params::Vec6& pose_acc) {
  return gen::leg_accelerations(to_generated(p), pose, pose_rate, pose_acc);
}

params::Efforts inverse_dynamics(const params::Params& p, const params::Vec9& q, const params::Vec9& qd, const params::Vec9& qdd) {
  params::Efforts efforts;
  gen::inverse_dynamics(to_generated(p), q, qd, qdd, efforts.F, efforts.M);
  return efforts;
}

params::Vec9 forward_dynamics(const params::Params& p, const params::Vec9& q, const params::Vec9& qd, const params::Vec6& F,
                           const params::Vec3& M) {
  return gen::forward_dynamics(to_generated(p), q, qd, F, M);
}

ref::LegModel leg_model(const params::Params& p) {
  const gen::Params<double> params = to_generated(p);
  return {[params](const params::Vec6& pose) -> params::Vec6 { return gen::leg_lengths(params, pose); },
          [params](const params::Vec6& pose) -> params::Mat6 { return gen::leg_jacobian(params, pose); }};
}

}  // namespace flightsim::generated_engine
