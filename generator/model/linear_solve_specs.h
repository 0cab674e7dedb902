// flightsim::model - the branch-free linear solves as functions of their own, emitted standalone
// (linear_solve.hpp) or once per solver header for the functions that call them.
#pragma once

#include "generator/codegen/function_spec.h"
#include "generator/sym/graph.h"

namespace flightsim::model {

/// solve_6x6(A, b): x with A x = b for a general nonsingular 6x6 A (unrolled Householder QR).
codegen::FunctionSpec solve_6x6_spec(sym::Graph& g);

/// solve_spd_9x9(A, b): x with A x = b for a symmetric positive definite 9x9 A (unrolled LDL^T).
codegen::FunctionSpec solve_spd_9x9_spec(sym::Graph& g);

/// N fresh symbols name1..nameN (throws if a name is taken: a result must not alias an input).
std::vector<sym::ExprId> fresh_symbols(sym::Graph& g, const std::string& name, int n);

}  // namespace flightsim::model
