// flightsim::sym - numeric interpreter: the third opinion in tests (graph vs emitted code vs reference).
#pragma once

#include <map>
#include <span>
#include <vector>

#include "generator/sym/graph.h"

namespace flightsim::sym {

/// Symbol -> value.
using Bindings = std::map<ExprId, double>;

/// Values of `roots` in double precision, evaluating each reachable node once with evaluate_op.
/// Throws Error naming the symbol if a reachable symbol has no binding.
std::vector<double> evaluate(const Graph& graph, std::span<const ExprId> roots, const Bindings& bindings);

}  // namespace flightsim::sym
