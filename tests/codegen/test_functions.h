// The functions of the emitted-code test: built by the build-time generator test_functions_main.cpp
// (which emits them as a header) and again by emitted_code_test.cpp (which interprets the same graphs).
#pragma once

#include <vector>

#include "generator/codegen/emit.h"
#include "generator/codegen/function_spec.h"
#include "generator/sym/graph.h"

namespace flightsim::codegen_test {

/// Size of the Householder system in `householder_solve`.
inline constexpr int kSolveSize = 4;

/// Every test function, its nodes built in `graph`. Building twice in fresh graphs gives the same ids.
/// Functions (inputs -> output):
/// - rotation_product(angles[3]) -> Rx(a) Ry(b) Rz(c), 3x3;
/// - rotation_product_jacobian(angles[3]) -> d vec(R) / d angles, 9x3 (vec row-major);
/// - rotated_norm(angles[3], v[3]) -> |R v + (0.3, -0.2, 1.5)|;
/// - divisions(in[3]) -> (x / y, (x - z) / (y z + 3), 1 / (x^2 + y^2 + 0.5));
/// - negative_powers(in[2]) -> (x^-1, x^-2 y, x^-5 + y^-3);
/// - copysign_ops(in[2]) -> (copysign(x, y), copysign(1, x) y, copysign(sqrt(x^2 + 1), x y));
/// - householder_solve(A[4x4], b[4]) -> x with A x = b;
/// - scaled(v[3]) -> (2 v0, 3 v1 + v2, v0 - v2);
/// - composed(angles[3], v[3]) -> by three calls (see its doc): input, earlier result and built arguments.
std::vector<codegen::FunctionSpec> test_function_specs(sym::Graph& graph);

/// The header the test functions are emitted into: flightsim_test/test_functions.hpp, namespace
/// flightsim::gen_test, templated on the scalar type.
codegen::FileSpec test_functions_file();

}  // namespace flightsim::codegen_test
