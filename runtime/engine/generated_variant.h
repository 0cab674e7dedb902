// One generated parameterized solver behind params:: value types. The CLI compiles one such solver per
// ring count n = 0..3 (generated_engine.cpp dispatches on the file's n); this header turns the functions
// of any of them into the same table of plain function pointers.
#pragma once

#include <utility>

#include "params/params.h"
#include "runtime/engine/generated_params.h"
#include "runtime/reference/fk_algorithms.h"

namespace flightsim::generated_engine {

/// A generated solver for one ring count, on the runtime's types (q of length 6 + rings).
struct Variant {
  int rings;
  params::Vec6 (*leg_lengths)(const params::Params&, const params::Vec6& pose);
  params::Mat6 (*leg_jacobian)(const params::Params&, const params::Vec6& pose);
  params::Vec6 (*leg_rates)(const params::Params&, const params::Vec6& pose, const params::Vec6& pose_rate);
  params::Vec6 (*leg_accelerations)(const params::Params&, const params::Vec6& pose, const params::Vec6& pose_rate,
                                    const params::Vec6& pose_acc);
  params::Efforts (*inverse_dynamics)(const params::Params&, const params::VecQ& q, const params::VecQ& qd,
                                      const params::VecQ& qdd);
  params::VecQ (*forward_dynamics)(const params::Params&, const params::VecQ& q, const params::VecQ& qd,
                                   const params::Vec6& F, const params::VecM& M);
  ref::LegModel (*leg_model)(const params::Params&);
  /// det W of the ring axes (the generated gimbal_determinant with three rings; 1 with fewer, which
  /// have no gimbal singularity, as ref::gimbal_determinant).
  double (*gimbal_determinant)(const params::Params&, const params::VecQ& q);
};

/// Defines struct `api`, the functions of the generated solver in namespace `ns` (with `n` rings) as
/// static members, for make_variant<api>(). A macro because a namespace cannot be a template argument.
#define FLIGHTSIM_GENERATED_API(api, ns, n)                                                   \
  struct api {                                                                                \
    static constexpr int kRings = n;                                                          \
    static auto defaults() { return ns::default_params<double>(); }                           \
    template <typename... A> static auto leg_lengths(A&&... a) { return ns::leg_lengths(std::forward<A>(a)...); } \
    template <typename... A> static auto leg_jacobian(A&&... a) { return ns::leg_jacobian(std::forward<A>(a)...); } \
    template <typename... A> static auto leg_rates(A&&... a) { return ns::leg_rates(std::forward<A>(a)...); } \
    template <typename... A> static auto leg_accelerations(A&&... a) { return ns::leg_accelerations(std::forward<A>(a)...); } \
    template <typename... A> static auto inverse_dynamics(A&&... a) { return ns::inverse_dynamics(std::forward<A>(a)...); } \
    template <typename... A> static auto forward_dynamics(A&&... a) { return ns::forward_dynamics(std::forward<A>(a)...); } \
  }

template <typename Api>
Variant make_variant() {
  constexpr int n = Api::kRings;
  using Q = Eigen::Matrix<double, 6 + n, 1>;
  using M = Eigen::Matrix<double, n, 1>;
  Variant v{};
  v.rings = n;
  v.leg_lengths = [](const params::Params& p, const params::Vec6& pose) -> params::Vec6 {
    return Api::leg_lengths(filled_from(p, Api::defaults()), pose);
  };
  v.leg_jacobian = [](const params::Params& p, const params::Vec6& pose) -> params::Mat6 {
    return Api::leg_jacobian(filled_from(p, Api::defaults()), pose);
  };
  v.leg_rates = [](const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate) -> params::Vec6 {
    return Api::leg_rates(filled_from(p, Api::defaults()), pose, pose_rate);
  };
  v.leg_accelerations = [](const params::Params& p, const params::Vec6& pose, const params::Vec6& pose_rate,
                           const params::Vec6& pose_acc) -> params::Vec6 {
    return Api::leg_accelerations(filled_from(p, Api::defaults()), pose, pose_rate, pose_acc);
  };
  v.inverse_dynamics = [](const params::Params& p, const params::VecQ& q, const params::VecQ& qd,
                          const params::VecQ& qdd) -> params::Efforts {
    const auto g = filled_from(p, Api::defaults());
    params::Efforts efforts;
    if constexpr (n == 0) {  // a plain hexapod's solver has no ring torques to write
      efforts.F = Api::inverse_dynamics(g, Q(q), Q(qd), Q(qdd));
      efforts.M.resize(0);
    } else {
      M ring_torques;
      Api::inverse_dynamics(g, Q(q), Q(qd), Q(qdd), efforts.F, ring_torques);
      efforts.M = ring_torques;
    }
    return efforts;
  };
  v.forward_dynamics = [](const params::Params& p, const params::VecQ& q, const params::VecQ& qd,
                          const params::Vec6& F, const params::VecM& ring_torques) -> params::VecQ {
    const auto g = filled_from(p, Api::defaults());
    if constexpr (n == 0) {
      return Api::forward_dynamics(g, Q(q), Q(qd), F);
    } else {
      return Api::forward_dynamics(g, Q(q), Q(qd), F, M(ring_torques));
    }
  };
  v.leg_model = [](const params::Params& p) -> ref::LegModel {
    const auto g = filled_from(p, Api::defaults());
    return {[g](const params::Vec6& pose) -> params::Vec6 { return Api::leg_lengths(g, pose); },
            [g](const params::Vec6& pose) -> params::Mat6 { return Api::leg_jacobian(g, pose); }};
  };
  v.gimbal_determinant = [](const params::Params& p, const params::VecQ& q) -> double {
    if constexpr (n == 3) {
      // Unqualified: found by argument-dependent lookup in the solver's namespace (only three-ring
      // solvers have the function, and this branch is only instantiated for them).
      return gimbal_determinant(filled_from(p, Api::defaults()), Q(q));
    } else {
      return 1.0;
    }
  };
  return v;
}

}  // namespace flightsim::generated_engine
