// Every function of both generated solvers and of linear_solve.hpp, instantiated for float and
// double: results are finite at the home pose, and the baked and parameterized solvers agree there.
#include <limits>
#include <string>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"
#include "flightsim/linear_solve.hpp"
#include "flightsim/solver.hpp"

namespace {

namespace baked = flightsim::gen_default;
namespace param = flightsim::gen;
namespace linear = flightsim::gen_linear;

template <typename T, int N>
using Vec = Eigen::Matrix<T, N, 1>;

// The two solvers evaluate one model; they differ only in which parameter products are folded at
// generation time (in double) instead of at run time (in T). That changes roundings, not the
// formulas: a few hundred roundings of eps(T) along the longest chains, amplified by the conditioning
// of the leg-force and mass-matrix solves (<= ~1e2 at the home pose): <= ~1e4 eps(T), relative to
// max(1, |value|).
template <typename T>
constexpr double kAgreement = 1e4 * std::numeric_limits<T>::epsilon();

/// Reports which function's result is not finite or differs between the two solvers, with both values.
template <typename Derived1, typename Derived2>
void check_results(const std::string& function, const Eigen::MatrixBase<Derived1>& baked_result,
                   const Eigen::MatrixBase<Derived2>& param_result, double tolerance) {
  const Eigen::MatrixXd b = baked_result.template cast<double>();
  const Eigen::MatrixXd p = param_result.template cast<double>();
  const double difference = ((b - p).array().abs() / b.array().abs().max(1.0)).maxCoeff();
  INFO(function << " at the home pose\n  default_solver: " << b.transpose()
                << "\n  solver(default_params): " << p.transpose() << "\n  largest relative difference " << difference
                << " (tolerance " << tolerance << ")");
  CHECK(b.allFinite());
  CHECK(p.allFinite());
  CHECK(difference <= tolerance);
}

}  // namespace

TEMPLATE_TEST_CASE("Every solver function is finite at the home pose and both variants agree", "[generated]", float,
                   double) {
  using T = TestType;
  const param::Params<T> params = param::default_params<T>();
  const Vec<T, 6> pose = Vec<T, 6>::Zero();
  const Vec<T, 6> pose_rate = (Vec<T, 6>() << T(0.1), T(-0.05), T(0.02), T(0.1), T(0.2), T(-0.1)).finished();
  const Vec<T, 6> pose_acc = (Vec<T, 6>() << T(-0.3), T(0.1), T(0.2), T(0.5), T(-0.2), T(0.3)).finished();
  const double tol = kAgreement<T>;

  const Vec<T, 6> legs = baked::leg_lengths(pose);
  check_results("leg_lengths", legs, param::leg_lengths(params, pose), tol);
  check_results("leg_jacobian", baked::leg_jacobian(pose), param::leg_jacobian(params, pose), tol);
  check_results("leg_rates", baked::leg_rates(pose, pose_rate), param::leg_rates(params, pose, pose_rate), tol);
  check_results("leg_accelerations", baked::leg_accelerations(pose, pose_rate, pose_acc),
                param::leg_accelerations(params, pose, pose_rate, pose_acc), tol);
  check_results("forward_kinematics", baked::forward_kinematics(legs, pose),
                param::forward_kinematics(params, legs, pose), tol);
  check_results("assembly_mode_ok (pose_rate's numbers as a pose)",
                Vec<T, 1>::Constant(baked::assembly_mode_ok(pose_rate)),
                Vec<T, 1>::Constant(param::assembly_mode_ok(params, pose_rate)), tol);

  const Vec<T, 9> q = Vec<T, 9>::Zero();
  const Vec<T, 9> qd = (Vec<T, 9>() << pose_rate, T(1.0), T(-0.5), T(2.0)).finished();
  const Vec<T, 9> qdd = (Vec<T, 9>() << pose_acc, T(0.4), T(0.1), T(-0.6)).finished();
  Vec<T, 6> f_baked, f_param;
  Vec<T, 3> m_baked, m_param;
  baked::inverse_dynamics(q, qd, qdd, f_baked, m_baked);
  param::inverse_dynamics(params, q, qd, qdd, f_param, m_param);
  check_results("inverse_dynamics F", f_baked, f_param, tol);
  check_results("inverse_dynamics M", m_baked, m_param, tol);
  check_results("forward_dynamics", baked::forward_dynamics(q, qd, f_baked, m_baked),
                param::forward_dynamics(params, q, qd, f_baked, m_baked), tol);
  check_results("mass_matrix", baked::mass_matrix(q), param::mass_matrix(params, q), tol);
  check_results("bias_forces", baked::bias_forces(q, qd), param::bias_forces(params, q, qd), tol);
  check_results("energy", baked::energy(q, qd), param::energy(params, q, qd), tol);
}

TEMPLATE_TEST_CASE("Both generated linear solves are finite on a well-conditioned system", "[generated]", float,
                   double) {
  using T = TestType;
  Eigen::Matrix<T, 6, 6> a6 = Eigen::Matrix<T, 6, 6>::Identity() * T(4);
  Eigen::Matrix<T, 9, 9> a9 = Eigen::Matrix<T, 9, 9>::Identity() * T(4);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < i; ++j) {
      const T off = T(0.1) * static_cast<T>(i - j);
      if (i < 6) {
        a6(i, j) = off;
        a6(j, i) = -off;
      }
      a9(i, j) = off;
      a9(j, i) = off;
    }
  const Vec<T, 6> ones6 = Vec<T, 6>::Ones();
  const Vec<T, 9> ones9 = Vec<T, 9>::Ones();
  const Vec<T, 6> x6 = linear::solve_6x6(a6, ones6);
  const Vec<T, 9> x9 = linear::solve_spd_9x9(a9, ones9);
  INFO("solve_6x6: " << x6.transpose() << "\nsolve_spd_9x9: " << x9.transpose());
  CHECK(x6.allFinite());
  CHECK(x9.allFinite());
  CHECK((a6 * x6 - ones6).norm() <= T(100) * std::numeric_limits<T>::epsilon());
  CHECK((a9 * x9 - ones9).norm() <= T(100) * std::numeric_limits<T>::epsilon());
}
