// The committed generated solvers behind one call shape, so a test can run the same sweep over gen::
// (runtime Params<T>) and gen_default:: (defaults baked in), in float or double.
#pragma once

#include "flightsim/default_solver.hpp"
#include "flightsim/solver.hpp"

namespace flightsim::test_support {

/// Result of inverse_dynamics: leg forces F (N) and ring torques M (N·m).
template <typename T>
struct GeneratedEfforts {
  gen::Vec<T, 6> F;
  gen::Vec<T, 3> M;
};

/// gen:: with its Params<T> bound.
template <typename T>
struct ParameterizedSolver {
  using V6 = gen::Vec<T, 6>;
  using V9 = gen::Vec<T, 9>;
  gen::Params<T> params;

  V6 leg_lengths(const V6& x) const { return gen::leg_lengths(params, x); }
  Eigen::Matrix<T, 6, 6> leg_jacobian(const V6& x) const { return gen::leg_jacobian(params, x); }
  V6 leg_rates(const V6& x, const V6& v) const { return gen::leg_rates(params, x, v); }
  V6 leg_accelerations(const V6& x, const V6& v, const V6& a) const { return gen::leg_accelerations(params, x, v, a); }
  V6 forward_kinematics(const V6& legs, const V6& guess) const { return gen::forward_kinematics(params, legs, guess); }
  T assembly_mode_ok(const V6& x) const { return gen::assembly_mode_ok(params, x); }
  GeneratedEfforts<T> inverse_dynamics(const V9& q, const V9& qd, const V9& qdd) const {
    GeneratedEfforts<T> e;
    gen::inverse_dynamics(params, q, qd, qdd, e.F, e.M);
    return e;
  }
  V9 forward_dynamics(const V9& q, const V9& qd, const V6& F, const gen::Vec<T, 3>& M) const {
    return gen::forward_dynamics(params, q, qd, F, M);
  }
  Eigen::Matrix<T, 9, 9> mass_matrix(const V9& q) const { return gen::mass_matrix(params, q); }
  V9 bias_forces(const V9& q, const V9& qd) const { return gen::bias_forces(params, q, qd); }
  T energy(const V9& q, const V9& qd) const { return gen::energy(params, q, qd)(0); }
};

/// gen_default:: (MODEL.md's defaults baked in as constants).
template <typename T>
struct BakedSolver {
  using V6 = gen_default::Vec<T, 6>;
  using V9 = gen_default::Vec<T, 9>;

  V6 leg_lengths(const V6& x) const { return gen_default::leg_lengths(x); }
  Eigen::Matrix<T, 6, 6> leg_jacobian(const V6& x) const { return gen_default::leg_jacobian(x); }
  V6 leg_rates(const V6& x, const V6& v) const { return gen_default::leg_rates(x, v); }
  V6 leg_accelerations(const V6& x, const V6& v, const V6& a) const { return gen_default::leg_accelerations(x, v, a); }
  V6 forward_kinematics(const V6& legs, const V6& guess) const { return gen_default::forward_kinematics(legs, guess); }
  T assembly_mode_ok(const V6& x) const { return gen_default::assembly_mode_ok(x); }
  GeneratedEfforts<T> inverse_dynamics(const V9& q, const V9& qd, const V9& qdd) const {
    GeneratedEfforts<T> e;
    gen_default::inverse_dynamics(q, qd, qdd, e.F, e.M);
    return e;
  }
  V9 forward_dynamics(const V9& q, const V9& qd, const V6& F, const gen_default::Vec<T, 3>& M) const {
    return gen_default::forward_dynamics(q, qd, F, M);
  }
  Eigen::Matrix<T, 9, 9> mass_matrix(const V9& q) const { return gen_default::mass_matrix(q); }
  V9 bias_forces(const V9& q, const V9& qd) const { return gen_default::bias_forces(q, qd); }
  T energy(const V9& q, const V9& qd) const { return gen_default::energy(q, qd)(0); }
};

}  // namespace flightsim::test_support
