// flightsim::codegen - the branch-free linear solves as functions of their own, emitted standalone
// (linear_solve.hpp) or once per solver header for the functions that call them.
#pragma once

#include "generator/codegen/function_spec.h"
#include "generator/sym/graph.h"

namespace flightsim::codegen {

/// solve_6x6(A, b): x with A x = b for a general nonsingular 6x6 A (unrolled Householder QR).
FunctionSpec solve_6x6_spec(sym::Graph& g);

/// solve_spd_9x9(A, b): x with A x = b for a symmetric positive definite 9x9 A (unrolled LDL^T).
FunctionSpec solve_spd_9x9_spec(sym::Graph& g);

}  // namespace flightsim::codegen
