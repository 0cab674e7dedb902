// One generated parameterized solver behind params:: value types. The CLI compiles one such solver per
// ring count n = 0..3 (generated_engine.cpp dispatches on the file's n); this header turns the functions
// of any of them into the same table of plain function pointers.
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "params/params.h"
#include "runtime/batch/evaluate_batch.h"
#include "runtime/engine/generated_engine.h"
#include "runtime/engine/generated_params.h"
#include "runtime/reference/fk_algorithms.h"

namespace flightsim::generated_engine {

/// A generated solver for one ring count: `bind` converts a parameter set to its Params<T> once and
/// returns its functions on the runtime's types.
struct Variant {
  int rings;
  BoundFunctions (*bind)(const params::Params& p);
};

/// Defines struct `api`, the functions of the generated solver in namespace `ns` (with `n` rings) as
/// static members, for make_variant<api>(). A macro because a namespace cannot be a template argument.
#define FLIGHTSIM_GENERATED_API(api, ns, n)                         \
  struct api {                                                      \
    static constexpr int kRings = n;                                \
    static auto defaults() { return ns::default_params<double>(); } \
    template <typename... A>                                        \
    static auto leg_lengths(A&&... a) {                             \
      return ns::leg_lengths(std::forward<A>(a)...);                \
    }                                                               \
    template <typename... A>                                        \
    static auto leg_jacobian(A&&... a) {                            \
      return ns::leg_jacobian(std::forward<A>(a)...);               \
    }                                                               \
    template <typename... A>                                        \
    static auto leg_rates(A&&... a) {                               \
      return ns::leg_rates(std::forward<A>(a)...);                  \
    }                                                               \
    template <typename... A>                                        \
    static auto leg_accelerations(A&&... a) {                       \
      return ns::leg_accelerations(std::forward<A>(a)...);          \
    }                                                               \
    template <typename... A>                                        \
    static auto inverse_dynamics(A&&... a) {                        \
      return ns::inverse_dynamics(std::forward<A>(a)...);           \
    }                                                               \
    template <typename... A>                                        \
    static auto forward_dynamics(A&&... a) {                        \
      return ns::forward_dynamics(std::forward<A>(a)...);           \
    }                                                               \
  }

/// The dynamic-size coordinate vectors as the fixed size a variant's solver takes.
template <typename Fixed>
std::vector<Fixed> fixed_copies(std::span<const params::VecQ> values) {
  return std::vector<Fixed>(values.begin(), values.end());
}

/// The batch functions of a variant's solver, bound to `g` (its Params<double>) broadcast to packets.
template <typename Api, typename GeneratedParams>
void bind_batches(BoundFunctions& f, const GeneratedParams& g) {
  constexpr int n = Api::kRings;
  constexpr int lanes = batch::kDefaultLanes<double>;
  using Q = Eigen::Matrix<double, 6 + n, 1>;
  using M = Eigen::Matrix<double, n, 1>;
  const auto gp = std::make_shared<const decltype(batch::broadcast<batch::Packet<double, lanes>>(g))>(
      batch::broadcast<batch::Packet<double, lanes>>(g));
  f.leg_lengths_batch = [gp](std::span<const params::Vec6> poses, std::span<params::Vec6> lengths,
                             const batch::Options& options) {
    batch::evaluate_batch<lanes>(std::make_tuple(poses), std::make_tuple(lengths), options,
                                 [&gp](const auto& pose, auto& L) { L = Api::leg_lengths(*gp, pose); });
  };
  f.leg_jacobian_batch = [gp](std::span<const params::Vec6> poses, std::span<params::Mat6> jacobians,
                              const batch::Options& options) {
    batch::evaluate_batch<lanes>(std::make_tuple(poses), std::make_tuple(jacobians), options,
                                 [&gp](const auto& pose, auto& J) { J = Api::leg_jacobian(*gp, pose); });
  };
  f.leg_rates_batch = [gp](std::span<const params::Vec6> poses, std::span<const params::Vec6> pose_rates,
                           std::span<params::Vec6> leg_rates, const batch::Options& options) {
    batch::evaluate_batch<lanes>(
        std::make_tuple(poses, pose_rates), std::make_tuple(leg_rates), options,
        [&gp](const auto& pose, const auto& rate, auto& Ld) { Ld = Api::leg_rates(*gp, pose, rate); });
  };
  f.inverse_dynamics_batch = [gp](std::span<const params::VecQ> q, std::span<const params::VecQ> qd,
                                  std::span<const params::VecQ> qdd, std::span<params::Efforts> efforts,
                                  const batch::Options& options) {
    const std::vector<Q> q_fixed = fixed_copies<Q>(q), qd_fixed = fixed_copies<Q>(qd), qdd_fixed = fixed_copies<Q>(qdd);
    std::vector<params::Vec6> forces(efforts.size());
    std::vector<M> torques(efforts.size());
    batch::evaluate_batch<lanes>(batch::inputs(q_fixed, qd_fixed, qdd_fixed), batch::outputs(forces, torques), options,
                                 [&gp](const auto& a, const auto& b, const auto& c, auto& F, auto& ring_torques) {
                                   if constexpr (n == 0) {  // a plain hexapod's solver has no ring torques
                                     F = Api::inverse_dynamics(*gp, a, b, c);
                                   } else {
                                     Api::inverse_dynamics(*gp, a, b, c, F, ring_torques);
                                   }
                                 });
    for (std::size_t k = 0; k < efforts.size(); ++k) efforts[k] = {forces[k], torques[k]};
  };
}

template <typename Api>
Variant make_variant() {
  constexpr int n = Api::kRings;
  using Q = Eigen::Matrix<double, 6 + n, 1>;
  using M = Eigen::Matrix<double, n, 1>;
  Variant v{n, nullptr};
  v.bind = [](const params::Params& p) -> BoundFunctions {
    // One conversion by field name, shared by every function of the binding.
    const auto g = std::make_shared<const decltype(Api::defaults())>(filled_from(p, Api::defaults()));
    BoundFunctions f;
    f.leg_lengths = [g](const params::Vec6& pose) -> params::Vec6 { return Api::leg_lengths(*g, pose); };
    f.leg_jacobian = [g](const params::Vec6& pose) -> params::Mat6 { return Api::leg_jacobian(*g, pose); };
    f.leg_rates = [g](const params::Vec6& pose, const params::Vec6& pose_rate) -> params::Vec6 {
      return Api::leg_rates(*g, pose, pose_rate);
    };
    f.leg_accelerations = [g](const params::Vec6& pose, const params::Vec6& pose_rate,
                              const params::Vec6& pose_acc) -> params::Vec6 {
      return Api::leg_accelerations(*g, pose, pose_rate, pose_acc);
    };
    f.inverse_dynamics = [g](const params::VecQ& q, const params::VecQ& qd, const params::VecQ& qdd) {
      params::Efforts efforts;
      if constexpr (n == 0) {  // a plain hexapod's solver has no ring torques to write
        efforts.F = Api::inverse_dynamics(*g, Q(q), Q(qd), Q(qdd));
        efforts.M.resize(0);
      } else {
        M ring_torques;
        Api::inverse_dynamics(*g, Q(q), Q(qd), Q(qdd), efforts.F, ring_torques);
        efforts.M = ring_torques;
      }
      return efforts;
    };
    f.forward_dynamics = [g](const params::VecQ& q, const params::VecQ& qd, const params::Vec6& F,
                             const params::VecM& ring_torques) -> params::VecQ {
      if constexpr (n == 0) {
        return Api::forward_dynamics(*g, Q(q), Q(qd), F);
      } else {
        return Api::forward_dynamics(*g, Q(q), Q(qd), F, M(ring_torques));
      }
    };
    f.gimbal_determinant = [g](const params::VecQ& q) -> double {
      if constexpr (n == 3) {
        // Unqualified: found by argument-dependent lookup in the solver's namespace (only three-ring
        // solvers have the function, and this branch is only instantiated for them).
        return gimbal_determinant(*g, Q(q));
      } else {
        return 1.0;
      }
    };
    bind_batches<Api>(f, *g);
    return f;
  };
  return v;
}

}  // namespace flightsim::generated_engine
