// sym::derivative, jacobian and time_derivative against central finite differences of the
// interpreter, and the memoization that differentiates each shared node once.
#include "generator/sym/differentiate.h"

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/sym/evaluate.h"
#include "generator/sym/rotation.h"
#include "generator/sym/traversal.h"

namespace {

namespace sym = flightsim::sym;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

// Central differences with step h: truncation h²/6·|f'''| and rounding ~eps·|f|/h. The domains below
// keep |f'''| <= 1e3 and |f| <= 10 (negative powers and sqrt stay on [0.5, 2]), so with h = 1e-5 the
// error is <= 1.7e-8 + 2.2e-10; 1e-7 leaves a factor ~5 of margin. Errors are absolute: every
// derivative here is O(1..100).
constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-7;
constexpr int kPointsPerRule = 25;
constexpr unsigned kSeed = 20240613;

/// name followed by the number i ("q1"); written without operator+ on a temporary, which trips GCC 12's
/// -Wrestrict false positive.
std::string indexed(const char* name, int i) {
  std::string out(name);
  out += std::to_string(i);
  return out;
}

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

double value_of(const Graph& g, ExprId root, const sym::Bindings& at) {
  return sym::evaluate(g, std::span(&root, 1), at)[0];
}

/// d f / d x at `at` by central differences of the interpreter.
double central_difference(const Graph& g, ExprId f, ExprId x, sym::Bindings at) {
  const double x0 = at.at(x);
  at[x] = x0 + kStep;
  const double plus = value_of(g, f, at);
  at[x] = x0 - kStep;
  const double minus = value_of(g, f, at);
  return (plus - minus) / (2.0 * kStep);
}

std::string describe(const Graph& g, const sym::Bindings& at) {
  std::string out;
  for (const auto& [symbol, value] : at) out += " " + g.symbol_name(symbol) + "=" + std::to_string(value);
  return out;
}

/// Reports the function, the point, the symbolic derivative and the finite difference together.
void check_derivative(const std::string& what, const Graph& g, double symbolic, double numeric, const sym::Bindings& at,
                      double tolerance = kFiniteDifferenceTolerance) {
  INFO(what << " at" << describe(g, at) << " (seed " << kSeed << ")\n  symbolic " << symbolic
            << "\n  central difference " << numeric << "\n  error " << std::abs(symbolic - numeric) << " > "
            << tolerance);
  CHECK(std::abs(symbolic - numeric) <= tolerance);
}

/// |v| in [0.3, 2] with a random sign: copysign's derivative is defined only away from 0.
double away_from_zero(std::mt19937& rng) { return uniform(rng, 0.3, 2.0) * (uniform(rng, -1.0, 1.0) < 0 ? -1.0 : 1.0); }

struct Rule {
  std::string name;
  std::function<Expr(const Expr&, const Expr&)> build;
  std::function<double(std::mt19937&)> draw_x;
  std::function<double(std::mt19937&)> draw_y;
};

std::vector<Rule> primitive_rules() {
  const auto wide = [](std::mt19937& rng) { return uniform(rng, -2.0, 2.0); };
  const auto positive = [](std::mt19937& rng) { return uniform(rng, 0.5, 2.0); };
  const auto signed_away = [](std::mt19937& rng) { return away_from_zero(rng); };
  return {
      {"x + y", [](const Expr& x, const Expr& y) { return x + y; }, wide, wide},
      {"x - y", [](const Expr& x, const Expr& y) { return x - y; }, wide, wide},
      {"x * y", [](const Expr& x, const Expr& y) { return x * y; }, wide, wide},
      {"x / y", [](const Expr& x, const Expr& y) { return x / y; }, wide, positive},
      {"-x * y", [](const Expr& x, const Expr& y) { return -x * y; }, wide, wide},
      {"x^2 y", [](const Expr& x, const Expr& y) { return sym::pow(x, 2) * y; }, wide, wide},
      {"x^3", [](const Expr& x, const Expr&) { return sym::pow(x, 3); }, wide, wide},
      {"x^5", [](const Expr& x, const Expr&) { return sym::pow(x, 5); }, wide, wide},
      {"x^-1", [](const Expr& x, const Expr&) { return sym::pow(x, -1); }, positive, wide},
      {"x^-2", [](const Expr& x, const Expr&) { return sym::pow(x, -2); }, positive, wide},
      {"x^-3 y", [](const Expr& x, const Expr& y) { return sym::pow(x, -3) * y; }, positive, wide},
      {"sqrt(x)", [](const Expr& x, const Expr&) { return sym::sqrt(x); }, positive, wide},
      {"sin(x)", [](const Expr& x, const Expr&) { return sym::sin(x); }, wide, wide},
      {"cos(x)", [](const Expr& x, const Expr&) { return sym::cos(x); }, wide, wide},
      {"sin(x y)", [](const Expr& x, const Expr& y) { return sym::sin(x * y); }, wide, wide},
      {"copysign(x, y)", [](const Expr& x, const Expr& y) { return sym::copysign(x, y); }, signed_away, signed_away},
      {"copysign(x y, y - 3)", [](const Expr& x, const Expr& y) { return sym::copysign(x * y, y - 3.0); }, signed_away,
       signed_away},
  };
}

/// Symbols x, y with f(x, y) = rule.
struct RuleGraph {
  Graph g;
  Expr x = sym::symbol(g, "x");
  Expr y = sym::symbol(g, "y");
};

}  // namespace

TEST_CASE("Each primitive's derivative matches central differences at random points", "[diff]") {
  std::mt19937 rng(kSeed);
  for (const Rule& rule : primitive_rules()) {
    RuleGraph r;
    const ExprId f = rule.build(r.x, r.y).id();
    const ExprId dfdx = sym::derivative(r.g, f, r.x.id());
    const ExprId dfdy = sym::derivative(r.g, f, r.y.id());
    for (int k = 0; k < kPointsPerRule; ++k) {
      const sym::Bindings at{{r.x.id(), rule.draw_x(rng)}, {r.y.id(), rule.draw_y(rng)}};
      check_derivative("d/dx " + rule.name, r.g, value_of(r.g, dfdx, at), central_difference(r.g, f, r.x.id(), at), at);
      check_derivative("d/dy " + rule.name, r.g, value_of(r.g, dfdy, at), central_difference(r.g, f, r.y.id(), at), at);
    }
  }
}

TEST_CASE("The derivative of a symbol is 1 and of an expression without it the constant 0", "[diff]") {
  RuleGraph r;
  const Expr f = sym::sin(r.y) * r.y + 3.0;
  CHECK(r.g.is_constant_value(sym::derivative(r.g, r.x.id(), r.x.id()), 1.0));
  CHECK(r.g.is_constant_value(sym::derivative(r.g, f.id(), r.x.id()), 0.0));
  CHECK(r.g.is_constant_value(sym::derivative(r.g, r.g.constant(2.5), r.x.id()), 0.0));
}

TEST_CASE("The Jacobian of Rx Ry Rz matches central differences in every entry", "[diff]") {
  Graph g;
  const sym::Vector3 angles(g, {sym::symbol(g, "a"), sym::symbol(g, "b"), sym::symbol(g, "c")});
  const sym::Matrix3 r = sym::rot_x(angles[0]) * sym::rot_y(angles[1]) * sym::rot_z(angles[2]);
  sym::Vector<9> entries(g);
  for (int k = 0; k < 9; ++k) entries.set(k, r(k / 3, k % 3));
  const sym::Matrix<9, 3> jac = sym::jacobian(entries, angles);
  std::mt19937 rng(kSeed + 1);
  for (int point = 0; point < kPointsPerRule; ++point) {
    sym::Bindings at;
    for (int i = 0; i < 3; ++i) at[angles[i].id()] = uniform(rng, -3.1, 3.1);
    for (int k = 0; k < 9; ++k) {
      for (int j = 0; j < 3; ++j) {
        check_derivative(
            "d R(" + std::to_string(k / 3) + "," + std::to_string(k % 3) + ") / d angle " + std::to_string(j), g,
            value_of(g, jac(k, j).id(), at), central_difference(g, entries[k].id(), angles[j].id(), at), at);
      }
    }
  }
}

TEST_CASE("The gradient of the norm of a rotated, shifted vector matches central differences", "[diff]") {
  Graph g;
  sym::Vector<6> inputs(g);
  const char* names[] = {"a", "b", "c", "v1", "v2", "v3"};
  for (int i = 0; i < 6; ++i) inputs.set(i, sym::symbol(g, names[i]));
  const sym::Vector3 v(g, {inputs[3], inputs[4], inputs[5]});
  const sym::Vector3 shift(g, {sym::constant(g, 0.3), sym::constant(g, -0.2), sym::constant(g, 1.5)});
  const sym::Matrix3 r = sym::rot_x(inputs[0]) * sym::rot_y(inputs[1]) * sym::rot_z(inputs[2]);
  const sym::Vector<1> length(g, {sym::norm(r * v + shift)});
  const sym::Matrix<1, 6> gradient = sym::jacobian(length, inputs);
  std::mt19937 rng(kSeed + 2);
  for (int point = 0; point < kPointsPerRule; ++point) {
    sym::Bindings at;
    for (int i = 0; i < 6; ++i) at[inputs[i].id()] = uniform(rng, i < 3 ? -3.1 : -1.0, i < 3 ? 3.1 : 1.0);
    for (int j = 0; j < 6; ++j) {
      check_derivative(std::string("d |R v + s| / d ") + names[j], g, value_of(g, gradient(0, j).id(), at),
                       central_difference(g, length[0].id(), inputs[j].id(), at), at);
    }
  }
}

TEST_CASE("The second time derivative of sin(q) is -sin(q) qd^2 + cos(q) qdd", "[diff]") {
  Graph g;
  const Expr q = sym::symbol(g, "q"), qd = sym::symbol(g, "qd"), qdd = sym::symbol(g, "qdd");
  const sym::RateMap rates{{q.id(), qd.id()}, {qd.id(), qdd.id()}};
  const Expr first = sym::time_derivative(sym::sin(q), rates);
  const Expr second = sym::time_derivative(first, rates);
  const Expr expected_first = sym::cos(q) * qd;
  const Expr expected_second = -sym::sin(q) * sym::pow(qd, 2) + sym::cos(q) * qdd;
  CHECK(first.same_as(expected_first));
  std::mt19937 rng(kSeed + 3);
  for (int point = 0; point < kPointsPerRule; ++point) {
    const sym::Bindings at{
        {q.id(), uniform(rng, -3.0, 3.0)}, {qd.id(), uniform(rng, -2.0, 2.0)}, {qdd.id(), uniform(rng, -2.0, 2.0)}};
    // Same formula, different association ((s qd) qd vs s qd²): a few roundings of O(4) values.
    check_derivative("d2/dt2 sin(q)", g, value_of(g, second.id(), at), value_of(g, expected_second.id(), at), at,
                     1e-14);
  }
}

TEST_CASE("Time derivatives along q(t) = q0 + v t + a t^2/2 match differences in t", "[diff]") {
  Graph g;
  sym::Vector3 q(g), qd(g), qdd(g);
  sym::RateMap rates;
  for (int i = 0; i < 3; ++i) {
    q.set(i, sym::symbol(g, indexed("q", i + 1)));
    qd.set(i, sym::symbol(g, indexed("qd", i + 1)));
    qdd.set(i, sym::symbol(g, indexed("qdd", i + 1)));
    rates.emplace(q[i].id(), qd[i].id());
    rates.emplace(qd[i].id(), qdd[i].id());
  }
  // A position-dependent function times a rate: its second derivative needs qdd and the product rule.
  const sym::Vector3 arm(g, {sym::constant(g, 0.4), sym::constant(g, -0.7), sym::constant(g, 0.2)});
  const Expr f = sym::norm(sym::rot_x(q[0]) * sym::rot_y(q[1]) * arm + q) * qd[2];
  const Expr df = sym::time_derivative(f, rates);
  const Expr ddf = sym::time_derivative(df, rates);
  std::mt19937 rng(kSeed + 4);
  for (int point = 0; point < kPointsPerRule; ++point) {
    std::array<double, 3> q0{}, v{}, a{};
    for (int i = 0; i < 3; ++i) {
      q0[i] = uniform(rng, -1.0, 1.0);
      v[i] = uniform(rng, -1.0, 1.0);
      a[i] = uniform(rng, -1.0, 1.0);
    }
    const auto state_at = [&](double t) {
      sym::Bindings b;
      for (int i = 0; i < 3; ++i) {
        b[q[i].id()] = q0[i] + v[i] * t + 0.5 * a[i] * t * t;
        b[qd[i].id()] = v[i] + a[i] * t;
        b[qdd[i].id()] = a[i];
      }
      return b;
    };
    const auto f_at = [&](ExprId root, double t) { return value_of(g, root, state_at(t)); };
    const double numeric_first = (f_at(f.id(), kStep) - f_at(f.id(), -kStep)) / (2.0 * kStep);
    const double numeric_second = (f_at(df.id(), kStep) - f_at(df.id(), -kStep)) / (2.0 * kStep);
    check_derivative("d/dt f", g, f_at(df.id(), 0.0), numeric_first, state_at(0.0));
    check_derivative("d2/dt2 f", g, f_at(ddf.id(), 0.0), numeric_second, state_at(0.0));
  }
}

TEST_CASE("A shared subexpression is differentiated once", "[diff]") {
  // s is a chain of 30 levels in which every level uses the previous one twice: 2^30 paths as a tree.
  const auto build_shared = [](const Expr& x) {
    Expr s = x;
    for (int k = 0; k < 30; ++k) s = sym::sin(s) * s + x;
    return s;
  };
  Graph alone;
  const Expr x1 = sym::symbol(alone, "x");
  const Expr s1 = build_shared(x1);
  const std::size_t before_alone = alone.size();
  sym::derivative(alone, s1.id(), x1.id());
  const std::size_t growth_alone = alone.size() - before_alone;

  Graph reused;
  const Expr x2 = sym::symbol(reused, "x");
  const Expr s2 = build_shared(x2);
  const Expr f = s2 * s2 + sym::sin(s2) - s2 / (s2 + 1.0);  // s used five times
  const std::size_t before_reused = reused.size();
  sym::derivative(reused, f.id(), x2.id());
  const std::size_t growth_reused = reused.size() - before_reused;
  // The outer expression has 6 non-leaf nodes; their rules add at most ~5 nodes each.
  INFO("derivative nodes: s alone " << growth_alone << ", f(s) " << growth_reused);
  CHECK(growth_reused <= growth_alone + 30);
  // Each of the 30 levels has 4 nodes, each rule adds at most 4: linear, not 2^30.
  const ExprId root = s1.id();
  const std::vector<ExprId> reachable = sym::reachable_nodes(alone, std::span(&root, 1));
  CHECK(growth_alone <= 4 * reachable.size());
}
