// sym::simplify_trig: the Pythagorean rewrite turns elementary angular velocities into the bare rate
// (node-identically), and expressions it cannot simplify keep their value.
#include "generator/sym/simplify.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/sym/differentiate.h"
#include "generator/sym/evaluate.h"
#include "generator/sym/print.h"
#include "generator/sym/rotation.h"

namespace {

namespace sym = flightsim::sym;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

constexpr unsigned kSeed = 99;
constexpr int kPoints = 40;
// The polynomial normal form expands products and sums coefficients: a few dozen roundings of values
// up to ~20 in magnitude, each <= eps/2 relative: ~1e-13. Compared relative to max(1, |value|).
constexpr double kValueTolerance = 1e-12;

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// How a simplified expression is compared with its expectation.
enum class Match {
  Node,   ///< the very same node (hash-consing makes this structural equality)
  Value,  ///< equal values at kPoints random points of `symbols`
};

/// Simplifies `input` and compares the result with `expected`; reports input, result and expectation
/// (as text, and at the failing point for value comparisons).
void check_simplified(const std::string& what, const Expr& input, const Expr& expected, Match match,
                      const std::vector<Expr>& symbols = {}, int max_terms = 256) {
  Graph& g = input.graph();
  const ExprId id = input.id();
  const ExprId result = sym::simplify_trig(g, std::span(&id, 1), max_terms)[0];
  const ExprId want = expected.id();
  INFO(what << "\n  input    " << sym::to_string(g, id) << "\n  result   " << sym::to_string(g, result)
            << "\n  expected " << sym::to_string(g, want));
  if (match == Match::Node) {
    CHECK(result == want);
    return;
  }
  std::mt19937 rng(kSeed);
  for (int k = 0; k < kPoints; ++k) {
    sym::Bindings at;
    std::string point;
    for (const Expr& s : symbols) {
      at[s.id()] = uniform(rng, -3.0, 3.0);
      point += " " + g.symbol_name(s.id()) + "=" + std::to_string(at[s.id()]);
    }
    const double value = sym::evaluate(g, std::span(&result, 1), at)[0];
    const double expected_value = sym::evaluate(g, std::span(&want, 1), at)[0];
    INFO("at" << point << " (seed " << kSeed << "): result " << value << ", expected " << expected_value);
    CHECK(std::abs(value - expected_value) <= kValueTolerance * std::max(1.0, std::abs(expected_value)));
  }
}

/// vee(dR/dt R^T) for R = rotation(q) with q moving at qd.
sym::Vector3 angular_velocity(const sym::Matrix3& r, const Expr& q, const Expr& qd) {
  const sym::RateMap rates{{q.id(), qd.id()}};
  return sym::vee(sym::time_derivative(r, rates) * r.transpose());
}

}  // namespace

TEST_CASE("vee(dRx/dt Rx^T) simplifies to exactly (qd, 0, 0), and likewise for Ry and Rz", "[sym]") {
  Graph g;
  const Expr q = sym::symbol(g, "q"), qd = sym::symbol(g, "qd");
  const Expr zero = sym::constant(g, 0.0);
  const sym::Matrix3 rotations[] = {sym::rot_x(q), sym::rot_y(q), sym::rot_z(q)};
  for (int axis = 0; axis < 3; ++axis) {
    const sym::Vector3 omega = sym::simplify_trig(angular_velocity(rotations[axis], q, qd));
    for (int i = 0; i < 3; ++i) {
      check_simplified("axis " + std::to_string(axis) + " component " + std::to_string(i), omega[i],
                       i == axis ? qd : zero, Match::Node);
    }
  }
}

TEST_CASE("Without the rewrite the angular velocity is c^2 qd + s^2 qd, not qd", "[sym]") {
  Graph g;
  const Expr q = sym::symbol(g, "q"), qd = sym::symbol(g, "qd");
  const sym::Vector3 raw = angular_velocity(sym::rot_x(q), q, qd);
  CHECK_FALSE(raw[0].same_as(qd));  // the test above is not passing trivially
  check_simplified("raw omega_x", raw[0], qd, Match::Node);
}

TEST_CASE("sin^2 + cos^2 of one argument becomes 1, also inside a polynomial", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  const Expr s = sym::sin(x * y), c = sym::cos(x * y);
  check_simplified("sin^2 + cos^2", sym::pow(s, 2) + sym::pow(c, 2), sym::constant(g, 1.0), Match::Node);
  check_simplified("y sin^2 + y cos^2", y * sym::pow(s, 2) + sym::pow(c, 2) * y, y, Match::Node);
  check_simplified("cos^4 + 2 sin^2 cos^2 + sin^4",
                   sym::pow(c, 4) + 2.0 * sym::pow(s, 2) * sym::pow(c, 2) + sym::pow(s, 4), sym::constant(g, 1.0),
                   Match::Node);
  check_simplified("(x + y)^2 - x^2 - 2 x y", sym::pow(x + y, 2) - sym::pow(x, 2) - 2.0 * x * y, sym::pow(y, 2),
                   Match::Node);
}

TEST_CASE("The angular velocity of Rx(a) Ry(b) keeps its value through simplification", "[sym]") {
  Graph g;
  const Expr a = sym::symbol(g, "a"), b = sym::symbol(g, "b"), ad = sym::symbol(g, "ad"), bd = sym::symbol(g, "bd");
  const sym::Matrix3 r = sym::rot_x(a) * sym::rot_y(b);
  const sym::RateMap rates{{a.id(), ad.id()}, {b.id(), bd.id()}};
  const sym::Vector3 raw = sym::vee(sym::time_derivative(r, rates) * r.transpose());
  // MODEL.md, Kinematics: omega = ex ad + Rx(a) ey bd = (ad, cos(a) bd, sin(a) bd).
  const Expr expected[] = {ad, sym::cos(a) * bd, sym::sin(a) * bd};
  for (int i = 0; i < 3; ++i) {
    check_simplified("component " + std::to_string(i) + " vs unsimplified", raw[i], raw[i], Match::Value,
                     {a, b, ad, bd});
    check_simplified("component " + std::to_string(i) + " vs ex ad + Rx ey bd", raw[i], expected[i], Match::Value,
                     {a, b, ad, bd});
  }
  check_simplified("x component", raw[0], ad, Match::Node);
}

TEST_CASE("Expressions without the identity keep their value, and oversized ones are returned unchanged", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y"), z = sym::symbol(g, "z");
  const std::vector<Expr> cases = {
      sym::sqrt(x * x + 1.0) + x / (y * y + 1.0),
      sym::sin(x) * sym::cos(y) + sym::pow(x, 5) - sym::pow(y, -2) * 0.5,
      (x + y) * (x - y) * sym::cos(x) + sym::pow(sym::cos(x), 3) * sym::sin(y),
      sym::pow(sym::cos(x), 2) * (3.0 + y) - sym::pow(x - z, 3),
  };
  for (std::size_t k = 0; k < cases.size(); ++k)
    check_simplified("case " + std::to_string(k), cases[k], cases[k], Match::Value, {x, y, z});
  const Expr w = sym::symbol(g, "w");
  // 495 monomials of degree <= 8 in four symbols: over the default limit of 256.
  const Expr big = sym::pow(x + y + z + w + 1.0, 4) * sym::pow(x - y + 2.0 * z - w + 3.0, 4);
  check_simplified("over the term limit", big, big, Match::Node);
  check_simplified("over a term limit of 10", sym::pow(x + y + z + 1.0, 3), sym::pow(x + y + z + 1.0, 3), Match::Node,
                   {}, 10);
}

TEST_CASE("A sum nested 100000 levels deep is returned unchanged without overflowing the stack", "[sym]") {
  // Far over the term limit, so the result must be the input; the pass has to get there with an
  // explicit stack (ARCHITECTURE.md: no recursion over the graph), not 100000 nested calls.
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  Expr sum = x;
  for (int k = 0; k < 100000; ++k) sum = sum + y * sym::sin(x + static_cast<double>(k));
  check_simplified("deep sum", sum, sum, Match::Node);
}
