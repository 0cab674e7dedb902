// sym::householder_solve and sym::ldlt_solve, built symbolically and evaluated by the interpreter,
// against Eigen's solvers on random well-conditioned systems of every size the model uses.
#include "generator/sym/linear_solve.h"

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "generator/sym/evaluate.h"

namespace {

namespace sym = flightsim::sym;
using sym::Expr;
using sym::Graph;

constexpr unsigned kSeed = 4242;
constexpr int kSystemsPerSize = 200;
// Systems with a larger 2-norm condition number are redrawn.
constexpr double kMaxCondition = 1e3;
// Both Householder QR and LDL^T of an SPD matrix are backward stable with backward error ~ n eps, so
// each solution's relative forward error is <= cond * n * eps (times a small constant); the two
// solutions differ by at most the sum. A factor of 10 covers the constant and the sum.
constexpr double kStabilityFactor = 10.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

double condition_number(const Eigen::MatrixXd& a) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
  const Eigen::VectorXd s = svd.singularValues();
  return s(0) / s(s.size() - 1);
}

/// Reports the system, both solutions and the bound when they differ by more than the bound.
void check_solution(const std::string& what, const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                    const Eigen::VectorXd& actual, const Eigen::VectorXd& expected) {
  const double cond = condition_number(a);
  const double tolerance = kStabilityFactor * cond * static_cast<double>(a.rows()) * kEps;
  const double error = (actual - expected).norm() / expected.norm();
  std::ostringstream text;
  text << what << " (seed " << kSeed << ", cond " << cond << ")\nA =\n"
       << a << "\nb = " << b.transpose() << "\nsymbolic x = " << actual.transpose()
       << "\nEigen x    = " << expected.transpose() << "\nrelative error " << error << " > " << tolerance;
  INFO(text.str());
  CHECK(error <= tolerance);
}

template <int N>
struct SymbolicSystem {
  Graph g;
  sym::Matrix<N, N> a{g};
  sym::Vector<N> b{g};
  explicit SymbolicSystem(bool lower_only) {
    for (int i = 0; i < N; ++i) {
      b.set(i, sym::symbol(g, "b" + std::to_string(i)));
      for (int j = 0; j < N; ++j) {
        // For LDL^T the upper triangle gets symbols that are never bound: reading one would throw.
        const std::string prefix = lower_only && j > i ? "unbound" : "a";
        a.set(i, j, sym::symbol(g, prefix + std::to_string(i) + "_" + std::to_string(j)));
      }
    }
  }
  Eigen::VectorXd evaluate(const sym::Vector<N>& x, const Eigen::MatrixXd& am, const Eigen::VectorXd& bv) const {
    sym::Bindings at;
    for (int i = 0; i < N; ++i) {
      at[b[i].id()] = bv[i];
      for (int j = 0; j < N; ++j)
        if (g.symbol_name(a(i, j).id())[0] == 'a') at[a(i, j).id()] = am(i, j);
    }
    const std::vector<double> values = sym::evaluate(g, x.ids(), at);
    return Eigen::Map<const Eigen::VectorXd>(values.data(), N);
  }
};

/// A random matrix with condition number <= kMaxCondition (redrawn until it is).
Eigen::MatrixXd well_conditioned(std::mt19937& rng, int n, bool spd) {
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  while (true) {
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = entry(rng);
    if (spd) m = m * m.transpose() + 0.05 * Eigen::MatrixXd::Identity(n, n);
    if (condition_number(m) <= kMaxCondition) return m;
  }
}

Eigen::VectorXd random_vector(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = entry(rng);
  return v;
}

template <int N>
void compare_householder(std::mt19937& rng) {
  SymbolicSystem<N> system(false);
  const sym::Vector<N> x = sym::householder_solve(system.a, system.b);
  for (int k = 0; k < kSystemsPerSize; ++k) {
    const Eigen::MatrixXd a = well_conditioned(rng, N, false);
    const Eigen::VectorXd b = random_vector(rng, N);
    check_solution("Householder " + std::to_string(N) + "x" + std::to_string(N), a, b, system.evaluate(x, a, b),
                   a.householderQr().solve(b));
  }
}

template <int N>
void compare_ldlt(std::mt19937& rng) {
  SymbolicSystem<N> system(true);
  const sym::Vector<N> x = sym::ldlt_solve(system.a, system.b);
  for (int k = 0; k < kSystemsPerSize; ++k) {
    const Eigen::MatrixXd a = well_conditioned(rng, N, true);
    const Eigen::VectorXd b = random_vector(rng, N);
    check_solution("LDL^T " + std::to_string(N) + "x" + std::to_string(N), a, b, system.evaluate(x, a, b),
                   a.ldlt().solve(b));
  }
}

}  // namespace

TEST_CASE("The symbolic Householder solve equals Eigen's QR solve for sizes 1 to 6", "[sym]") {
  std::mt19937 rng(kSeed);
  [&rng]<int... I>(std::integer_sequence<int, I...>) { (compare_householder<I + 1>(rng), ...); }
  (std::make_integer_sequence<int, 6>{});
}

TEST_CASE("The symbolic LDL^T solve equals Eigen's LDL^T solve for sizes 1 to 9, reading only the lower triangle",
          "[sym]") {
  std::mt19937 rng(kSeed + 1);
  [&rng]<int... I>(std::integer_sequence<int, I...>) { (compare_ldlt<I + 1>(rng), ...); }
  (std::make_integer_sequence<int, 9>{});
}

TEST_CASE("A constant system with a zero leading pivot folds to the constant solution", "[sym]") {
  // LU without pivoting would divide by a(0, 0) = 0; Householder needs no pivoting.
  Graph g;
  const double values[3][3] = {{0.0, 2.0, 1.0}, {1.0, 0.0, 0.0}, {3.0, 1.0, 4.0}};
  sym::Matrix3 a(g);
  Eigen::Matrix3d am;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a.set(i, j, sym::constant(g, values[i][j]));
      am(i, j) = values[i][j];
    }
  const sym::Vector3 b(g, {sym::constant(g, 1.0), sym::constant(g, -2.0), sym::constant(g, 0.5)});
  const sym::Vector3 x = sym::householder_solve(a, b);
  Eigen::VectorXd actual(3);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(x[i].node().op == sym::Op::Constant);
    actual[i] = x[i].node().payload;
  }
  check_solution("constant 3x3", am, Eigen::Vector3d(1.0, -2.0, 0.5), actual,
                 am.fullPivLu().solve(Eigen::Vector3d(1.0, -2.0, 0.5)));
}

TEST_CASE("A singular system gives non-finite values, not an exception", "[sym]") {
  SymbolicSystem<3> system(false);
  const sym::Vector3 x = sym::householder_solve(system.a, system.b);
  const Eigen::VectorXd values = system.evaluate(x, Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Ones(3));
  INFO("x at A = 0: " << values.transpose());
  CHECK_FALSE(values.allFinite());
}
