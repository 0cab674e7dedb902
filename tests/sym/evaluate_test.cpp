// sym::evaluate, the interpreter: each op against std:: math, composed expressions against hand
// code, several roots at once, and the error for a symbol without a value.
#include "generator/sym/evaluate.h"

#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "generator/sym/check.h"
#include "generator/sym/rotation.h"

namespace {

namespace sym = flightsim::sym;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

constexpr unsigned kSeed = 7321;
constexpr int kPoints = 50;
// Single ops are evaluated by the same std:: call as the expectation: bit-identical.
constexpr double kExact = 0.0;
// |R v + s| with R = Rx Ry Rz: the interpreter multiplies in its own association order, Eigen in
// its own. About 30 roundings of O(1) values, each <= eps/2: ~4e-15; 1e-14 gives margin.
constexpr double kCompositeTolerance = 1e-14;

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// Reports the expression, the inputs, the interpreter's value and the expected value.
void check_value(const std::string& what, const std::string& inputs, double actual, double expected, double tolerance) {
  INFO(what << " at " << inputs << " (seed " << kSeed << ")\n  interpreter " << actual << "\n  expected    "
            << expected);
  CHECK(std::abs(actual - expected) <= tolerance);
}

struct OpCase {
  std::string name;
  std::function<Expr(const Expr&, const Expr&)> build;
  std::function<double(double, double)> expected;
};

std::vector<OpCase> op_cases() {
  return {
      {"x + y", [](const Expr& x, const Expr& y) { return x + y; }, [](double x, double y) { return x + y; }},
      {"x - y", [](const Expr& x, const Expr& y) { return x - y; }, [](double x, double y) { return x - y; }},
      {"x * y", [](const Expr& x, const Expr& y) { return x * y; }, [](double x, double y) { return x * y; }},
      {"x / y", [](const Expr& x, const Expr& y) { return x / y; }, [](double x, double y) { return x / y; }},
      {"-x", [](const Expr& x, const Expr&) { return -x; }, [](double x, double) { return -x; }},
      {"x^3", [](const Expr& x, const Expr&) { return sym::pow(x, 3); },
       [](double x, double) { return std::pow(x, 3.0); }},
      {"x^-2", [](const Expr& x, const Expr&) { return sym::pow(x, -2); },
       [](double x, double) { return std::pow(x, -2.0); }},
      {"sqrt(y)", [](const Expr&, const Expr& y) { return sym::sqrt(y); },
       [](double, double y) { return std::sqrt(y); }},
      {"sin(x)", [](const Expr& x, const Expr&) { return sym::sin(x); }, [](double x, double) { return std::sin(x); }},
      {"cos(x)", [](const Expr& x, const Expr&) { return sym::cos(x); }, [](double x, double) { return std::cos(x); }},
      {"copysign(y, x)", [](const Expr& x, const Expr& y) { return sym::copysign(y, x); },
       [](double x, double y) { return std::copysign(y, x); }},
  };
}

}  // namespace

TEST_CASE("The interpreter computes each op exactly as the std:: function does", "[sym]") {
  std::mt19937 rng(kSeed);
  for (const OpCase& op : op_cases()) {
    Graph g;
    const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
    const ExprId root = op.build(x, y).id();
    for (int k = 0; k < kPoints; ++k) {
      const double xv = uniform(rng, -3.0, 3.0), yv = uniform(rng, 0.1, 3.0);
      const double value = sym::evaluate(g, std::span(&root, 1), {{x.id(), xv}, {y.id(), yv}})[0];
      check_value(op.name, "x=" + std::to_string(xv) + " y=" + std::to_string(yv), value, op.expected(xv, yv), kExact);
    }
  }
}

TEST_CASE("The interpreter agrees with Eigen on the norm of a rotated, shifted vector", "[sym]") {
  Graph g;
  const Expr a = sym::symbol(g, "a"), b = sym::symbol(g, "b"), c = sym::symbol(g, "c");
  const sym::Vector3 v(g, {sym::symbol(g, "v1"), sym::symbol(g, "v2"), sym::symbol(g, "v3")});
  const sym::Vector3 shift(g, {sym::constant(g, 0.25), sym::constant(g, -1.0), sym::constant(g, 0.5)});
  const ExprId root = sym::norm(sym::rot_x(a) * sym::rot_y(b) * sym::rot_z(c) * v + shift).id();
  std::mt19937 rng(kSeed + 1);
  for (int k = 0; k < kPoints; ++k) {
    const Eigen::Vector3d angles(uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3));
    const Eigen::Vector3d vec(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
    const double expected = (r * vec + Eigen::Vector3d(0.25, -1.0, 0.5)).norm();
    const sym::Bindings at{{a.id(), angles[0]}, {b.id(), angles[1]}, {c.id(), angles[2]},
                           {v[0].id(), vec[0]}, {v[1].id(), vec[1]}, {v[2].id(), vec[2]}};
    std::ostringstream inputs;
    inputs << "angles " << angles.transpose() << ", v " << vec.transpose();
    check_value("|Rx Ry Rz v + s|", inputs.str(), sym::evaluate(g, std::span(&root, 1), at)[0], expected,
                kCompositeTolerance);
  }
}

TEST_CASE("Several roots are evaluated together, constants and symbols included", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x");
  const Expr shared = sym::sin(x) * 3.0;
  const std::vector<ExprId> roots{shared.id(), (shared + x).id(), x.id(), g.constant(2.5), shared.id()};
  const std::vector<double> values = sym::evaluate(g, roots, {{x.id(), 0.7}});
  REQUIRE(values.size() == roots.size());
  check_value("sin(x) 3", "x=0.7", values[0], std::sin(0.7) * 3.0, kExact);
  check_value("sin(x) 3 + x", "x=0.7", values[1], std::sin(0.7) * 3.0 + 0.7, kExact);
  check_value("x", "x=0.7", values[2], 0.7, kExact);
  check_value("2.5", "x=0.7", values[3], 2.5, kExact);
  check_value("repeated root", "x=0.7", values[4], values[0], kExact);
}

TEST_CASE("Evaluating a symbol without a value throws sym::Error naming it", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x");
  const Expr unbound = sym::symbol(g, "pitch_rate");
  const ExprId root = (x * unbound + 1.0).id();
  CHECK_THROWS_AS(sym::evaluate(g, std::span(&root, 1), {{x.id(), 1.0}}), sym::Error);
  CHECK_THROWS_WITH(sym::evaluate(g, std::span(&root, 1), {{x.id(), 1.0}}), Catch::Contains("'pitch_rate'"));
  // Unreachable symbols need no value.
  const ExprId only_x = (x * 2.0).id();
  CHECK(sym::evaluate(g, std::span(&only_x, 1), {{x.id(), 1.5}})[0] == 3.0);
}
