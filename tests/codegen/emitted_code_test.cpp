// Emitted code equals the interpreter: the header written at build time by codegen-test-functions is
// compiled here for float and double, and each function is compared with sym::evaluate of the same
// graph at seeded random inputs.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "codegen/test_functions.h"
#include "flightsim_test/test_functions.hpp"
#include "generator/sym/evaluate.h"

namespace {

namespace sym = flightsim::sym;
namespace codegen = flightsim::codegen;
namespace gen = flightsim::gen_test;

constexpr unsigned kSeed = 515;
constexpr int kPoints = 200;
// double: the emitted code performs the interpreter's operations in the same order; only integer
// powers differ (products vs std::pow, a few ulps), amplified by at most ~1e2 through the rest of
// each function (rotations are orthogonal, the solved systems have cond <= ~10): <= ~1e-13.
constexpr double kDoubleTolerance = 1e-12;
// float: every op rounds to 6e-8; the longest chains (the 4x4 Householder solve) have ~200 ops with
// cond <= ~10, so <= 200 * 6e-8 * 10 = 1.2e-4 in the worst case. Inputs are rounded to float first,
// so the interpreter sees exactly the float inputs.
constexpr double kFloatTolerance = 2e-4;

template <typename T>
constexpr double kTolerance = std::is_same_v<T, float> ? kFloatTolerance : kDoubleTolerance;

using Values = std::vector<double>;  // one argument's elements, row-major

template <typename T, int R, int C>
Eigen::Matrix<T, R, C> to_eigen(const Values& v) {
  Eigen::Matrix<T, R, C> m;
  for (int k = 0; k < R * C; ++k) m(k / C, k % C) = static_cast<T>(v[static_cast<std::size_t>(k)]);
  return m;
}

template <typename Derived>
Values flat(const Eigen::MatrixBase<Derived>& m) {
  Values out;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out.push_back(static_cast<double>(m(i, j)));
  return out;
}

/// Calls the emitted function `name` with scalar type T.
template <typename T>
Values call_emitted(const std::string& name, const std::vector<Values>& in) {
  if (name == "rotation_product") return flat(gen::rotation_product(to_eigen<T, 3, 1>(in[0])));
  if (name == "rotation_product_jacobian") return flat(gen::rotation_product_jacobian(to_eigen<T, 3, 1>(in[0])));
  if (name == "rotated_norm") return flat(gen::rotated_norm(to_eigen<T, 3, 1>(in[0]), to_eigen<T, 3, 1>(in[1])));
  if (name == "divisions") return flat(gen::divisions(to_eigen<T, 3, 1>(in[0])));
  if (name == "negative_powers") return flat(gen::negative_powers(to_eigen<T, 2, 1>(in[0])));
  if (name == "copysign_ops") return flat(gen::copysign_ops(to_eigen<T, 2, 1>(in[0])));
  constexpr int n = flightsim::codegen_test::kSolveSize;
  if (name == "householder_solve")
    return flat(gen::householder_solve(to_eigen<T, n, n>(in[0]), to_eigen<T, n, 1>(in[1])));
  if (name == "scaled") return flat(gen::scaled(to_eigen<T, 3, 1>(in[0])));
  if (name == "composed") return flat(gen::composed(to_eigen<T, 3, 1>(in[0]), to_eigen<T, 3, 1>(in[1])));
  if (name == "mixed_angles") return flat(gen::mixed_angles(to_eigen<T, 3, 1>(in[0])));
  FAIL("no caller for emitted function " << name);
  return {};
}

/// Random inputs for `name`, each rounded to T so both sides see the same values.
template <typename T>
std::vector<Values> draw_inputs(const codegen::FunctionSpec& spec, std::mt19937& rng) {
  const auto uniform = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto signed_magnitude = [&uniform](double lo, double hi) {
    return uniform(lo, hi) * (uniform(-1, 1) < 0 ? -1 : 1);
  };
  std::vector<Values> inputs;
  for (std::size_t arg = 0; arg < spec.inputs.size(); ++arg) {
    Values v;
    const std::size_t size = spec.inputs[arg].elements.size();
    for (std::size_t k = 0; k < size; ++k) {
      double value = 0;
      if (spec.name == "divisions")
        value = k == 0 ? uniform(-2, 2) : uniform(0.5, 2);
      else if (spec.name == "negative_powers")
        value = signed_magnitude(0.5, 2);
      else if (spec.name == "copysign_ops")
        value = signed_magnitude(0.2, 2);
      else if (spec.name == "householder_solve" && arg == 0)  // diagonally dominant: cond <= ~10
        value = uniform(-1, 1) + (k % (flightsim::codegen_test::kSolveSize + 1) == 0 ? 4.0 : 0.0);
      else if (arg == 0 && spec.name != "householder_solve")
        value = uniform(-std::numbers::pi, std::numbers::pi);  // angles
      else
        value = uniform(-1, 1);
      v.push_back(static_cast<double>(static_cast<T>(value)));
    }
    inputs.push_back(v);
  }
  return inputs;
}

const codegen::FunctionSpec& spec_named(const std::vector<codegen::FunctionSpec>& specs, const std::string& name) {
  for (const codegen::FunctionSpec& spec : specs)
    if (spec.name == name) return spec;
  FAIL("no spec named " << name);
  return specs.front();
}

/// The interpreter's value of a spec's single output; calls are evaluated as their callee's graph at
/// the argument values, independently of how the scheduler and emitter lay them out.
Values interpret(const sym::Graph& g, const std::vector<codegen::FunctionSpec>& specs,
                 const codegen::FunctionSpec& spec, const std::vector<Values>& in) {
  sym::Bindings at;
  for (std::size_t arg = 0; arg < spec.inputs.size(); ++arg)
    for (std::size_t k = 0; k < in[arg].size(); ++k) at[spec.inputs[arg].elements[k]] = in[arg][k];
  for (const codegen::Call& call : spec.calls) {
    std::vector<Values> arguments;
    for (const codegen::Argument& argument : call.arguments)
      arguments.push_back(sym::evaluate(g, argument.elements, at));
    const Values result = interpret(g, specs, spec_named(specs, call.callee), arguments);
    for (std::size_t k = 0; k < result.size(); ++k) at[call.result.elements[k]] = result[k];
  }
  return sym::evaluate(g, spec.outputs.at(0).elements, at);
}

std::string show(const std::vector<Values>& in) {
  std::ostringstream out;
  out.precision(17);
  for (const Values& v : in) {
    out << "\n  [";
    for (const double x : v) out << " " << x;
    out << " ]";
  }
  return out.str();
}

/// Compares emitted and interpreted values element by element, reporting the inputs and both outputs.
void check_function(const std::string& name, const char* scalar, const std::vector<Values>& in, const Values& emitted,
                    const Values& interpreted, double tolerance) {
  REQUIRE(emitted.size() == interpreted.size());
  for (std::size_t k = 0; k < emitted.size(); ++k) {
    const double error = std::abs(emitted[k] - interpreted[k]) / std::max(1.0, std::abs(interpreted[k]));
    INFO(name << "<" << scalar << "> element " << k << " (seed " << kSeed << ") at inputs:" << show(in)
              << "\n  emitted     " << emitted[k] << "\n  interpreter " << interpreted[k] << "\n  relative error "
              << error << " > " << tolerance);
    CHECK(error <= tolerance);
  }
}

}  // namespace

TEMPLATE_TEST_CASE("Every emitted test function equals the interpreter at random inputs", "[generated]", float,
                   double) {
  sym::Graph g;
  const std::vector<codegen::FunctionSpec> specs = flightsim::codegen_test::test_function_specs(g);
  REQUIRE(specs.size() == 10);
  std::mt19937 rng(kSeed);
  for (const codegen::FunctionSpec& spec : specs) {
    REQUIRE(spec.outputs.size() == 1);  // every test function returns its result by value
    for (int point = 0; point < kPoints; ++point) {
      const std::vector<Values> inputs = draw_inputs<TestType>(spec, rng);
      check_function(spec.name, std::is_same_v<TestType, float> ? "float" : "double", inputs,
                     call_emitted<TestType>(spec.name, inputs), interpret(g, specs, spec, inputs),
                     kTolerance<TestType>);
    }
  }
}

TEST_CASE("Emitted test functions are noexcept and keep the scalar type", "[generated]") {
  const Eigen::Vector3f angles = Eigen::Vector3f::Zero();
  STATIC_REQUIRE(noexcept(gen::rotation_product(angles)));
  STATIC_REQUIRE(std::is_same_v<decltype(gen::rotation_product(angles)), Eigen::Matrix<float, 3, 3>>);
  STATIC_REQUIRE(
      std::is_same_v<decltype(gen::rotated_norm(Eigen::Vector3d(), Eigen::Vector3d())), gen::Vec<double, 1>>);
  CHECK(gen::rotation_product(angles).isIdentity());
}
