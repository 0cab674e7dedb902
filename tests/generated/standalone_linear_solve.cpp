// Contract test: flightsim/linear_solve.hpp compiles alone (Eigen only) as C++14 with -Werror, no
// exceptions and no RTTI, and both solves instantiate for float and double.
#include "flightsim/linear_solve.hpp"

namespace {

namespace gen = flightsim::gen_linear;

/// 0 when both solves of a diagonally dominant system are finite, else the number that are not.
template <typename T>
int non_finite_results() {
  const Eigen::Matrix<T, 6, 6> a6 =
      Eigen::Matrix<T, 6, 6>::Identity() * T(3) + Eigen::Matrix<T, 6, 6>::Constant(T(0.1));
  const Eigen::Matrix<T, 9, 9> a9 =
      Eigen::Matrix<T, 9, 9>::Identity() * T(3) + Eigen::Matrix<T, 9, 9>::Constant(T(0.1));
  const gen::Vec<T, 6> b6 = gen::Vec<T, 6>::Ones();
  const gen::Vec<T, 9> b9 = gen::Vec<T, 9>::Ones();
  int bad = 0;
  bad += gen::solve_6x6(a6, b6).allFinite() ? 0 : 1;
  bad += gen::solve_spd_9x9(a9, b9).allFinite() ? 0 : 1;
  return bad;
}

}  // namespace

int standalone_linear_solve_probe();
int standalone_linear_solve_probe() { return non_finite_results<float>() + non_finite_results<double>(); }
