// flightsim::codegen - a struct argument (e.g. Params<T>) added to exactly the functions that read it.
#pragma once

#include <vector>

#include "generator/codegen/function_spec.h"

namespace flightsim::codegen {

/// Makes `argument` (a struct of symbols) the first input of every function in `specs` that reads one
/// of its elements, directly or through a call of an earlier function, and passes it on in those calls.
/// A function that reads none (e.g. a linear solve) keeps its inputs.
void add_struct_input(const sym::Graph& g, std::vector<FunctionSpec>& specs, const Argument& argument);

}  // namespace flightsim::codegen
