// Accuracy of the generated branch-free solves (flightsim/linear_solve.hpp) against Eigen's FullPivLU
// on 10^5 random well-conditioned systems each, in double and in float; the largest errors are
// reported as warnings.
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "flightsim/linear_solve.hpp"

namespace {

namespace linear = flightsim::gen_linear;

constexpr unsigned kSeed = 8675309;
constexpr int kSystems = 100000;
// Every matrix has 2-norm condition number kCondition by construction: A = U diag(s) V^T with random
// orthogonal U, V (Q factors of Gaussian matrices) and singular values s_0 = 1, s_{n-1} = kCondition,
// the others log-uniform in between; SPD matrices are Q diag(l) Q^T with eigenvalues chosen the same
// way. Rounding A to float changes the condition number by a relative ~kCondition * 6e-8, negligible.
constexpr double kCondition = 1e3;
// Householder QR and LDL^T of an SPD matrix are backward stable with a backward error that in
// practice grows like n eps (the worst-case constants are ~n^2 but are not approached on random
// matrices); FullPivLU likewise. The relative forward error of each is then <= cond * n * eps, and
// the two differ by at most the sum of both. A factor of 10 covers the sum and the constants.
constexpr double kStabilityFactor = 10.0;

template <int N>
Eigen::Matrix<double, N, N> random_orthogonal(std::mt19937& rng) {
  std::normal_distribution<double> gaussian;
  Eigen::Matrix<double, N, N> g;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) g(i, j) = gaussian(rng);
  return Eigen::HouseholderQR<Eigen::Matrix<double, N, N>>(g).householderQ();
}

/// 1, kCondition and N - 2 values log-uniform in between, in random order.
template <int N>
Eigen::Matrix<double, N, 1> spectrum(std::mt19937& rng) {
  std::uniform_real_distribution<double> exponent(0.0, std::log10(kCondition));
  Eigen::Matrix<double, N, 1> s;
  for (int i = 0; i < N; ++i) s[i] = std::pow(10.0, exponent(rng));
  std::uniform_int_distribution<int> pick(0, N - 1);
  const int smallest = pick(rng);
  int largest = pick(rng);
  while (largest == smallest) largest = pick(rng);
  s[smallest] = 1.0;
  s[largest] = kCondition;
  return s;
}

template <int N>
Eigen::Matrix<double, N, N> general_system(std::mt19937& rng) {
  return random_orthogonal<N>(rng) * spectrum<N>(rng).asDiagonal() * random_orthogonal<N>(rng).transpose();
}

template <int N>
Eigen::Matrix<double, N, N> spd_system(std::mt19937& rng) {
  const Eigen::Matrix<double, N, N> q = random_orthogonal<N>(rng);
  const Eigen::Matrix<double, N, N> a = q * spectrum<N>(rng).asDiagonal() * q.transpose();
  return (a + a.transpose()) / 2.0;  // exactly symmetric, as the solver assumes
}

template <int N>
Eigen::Matrix<double, N, 1> random_rhs(std::mt19937& rng) {
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Eigen::Matrix<double, N, 1> b;
  for (int i = 0; i < N; ++i) b[i] = entry(rng);
  return b;
}

/// The worst system seen: its error, and A, b and both solutions for the report.
struct Worst {
  double error = 0.0;
  std::string system;
};

/// Reports the largest error with its system and the bound, and expects the error within the bound.
void check_accuracy(const std::string& what, const Worst& worst, double bound) {
  WARN(what << ": largest relative error over " << kSystems << " systems with cond " << kCondition << " is "
            << worst.error << " (bound " << bound << ", " << worst.error / bound << " of it)");
  INFO(what << " (seed " << kSeed << ")" << worst.system << "\nrelative error " << worst.error << " > bound " << bound);
  CHECK(worst.error <= bound);
}

/// Solves kSystems systems drawn by `draw` with `solve` in scalar T and compares with FullPivLU (in
/// double, on the system rounded to T, so both solve exactly the same system).
template <typename T, int N, typename Draw, typename Solve>
Worst worst_error(std::mt19937& rng, Draw draw, Solve solve) {
  Worst worst;
  for (int k = 0; k < kSystems; ++k) {
    const Eigen::Matrix<T, N, N> a = draw(rng).template cast<T>();
    const Eigen::Matrix<T, N, 1> b = random_rhs<N>(rng).template cast<T>();
    const Eigen::Matrix<double, N, 1> x = solve(a, b).template cast<double>();
    const Eigen::Matrix<double, N, 1> reference =
        a.template cast<double>().fullPivLu().solve(b.template cast<double>());
    const double error = (x - reference).norm() / reference.norm();
    if (!(error <= worst.error)) {  // also catches NaN
      std::ostringstream text;
      text.precision(17);
      text << "\nsystem " << k << "\nA =\n"
           << a << "\nb = " << b.transpose() << "\ngenerated x = " << x.transpose()
           << "\nFullPivLU x = " << reference.transpose();
      worst = {std::isnan(error) ? std::numeric_limits<double>::infinity() : error, text.str()};
    }
  }
  return worst;
}

template <typename T>
double bound_for(int n) {
  return kStabilityFactor * kCondition * n * static_cast<double>(std::numeric_limits<T>::epsilon());
}

template <typename T>
const char* scalar_name() {
  return std::is_same_v<T, float> ? "float" : "double";
}

}  // namespace

TEMPLATE_TEST_CASE("solve_6x6 matches FullPivLU on 10^5 random systems with condition number 1e3", "[generated]", float,
                   double) {
  std::mt19937 rng(kSeed);
  const Worst worst = worst_error<TestType, 6>(rng, general_system<6>,
                                               [](const auto& a, const auto& b) { return linear::solve_6x6(a, b); });
  check_accuracy(std::string("solve_6x6<") + scalar_name<TestType>() + ">", worst, bound_for<TestType>(6));
}

TEMPLATE_TEST_CASE("solve_spd_9x9 matches FullPivLU on 10^5 random SPD systems with condition number 1e3",
                   "[generated]", float, double) {
  std::mt19937 rng(kSeed + 1);
  const Worst worst = worst_error<TestType, 9>(
      rng, spd_system<9>, [](const auto& a, const auto& b) { return linear::solve_spd_9x9(a, b); });
  check_accuracy(std::string("solve_spd_9x9<") + scalar_name<TestType>() + ">", worst, bound_for<TestType>(9));
}
