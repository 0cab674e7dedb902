// flightsim::sym - reachability over the DAG with an explicit stack (a deep graph cannot overflow it).
#pragma once

#include <span>
#include <vector>

#include "generator/sym/graph.h"

namespace flightsim::sym {

/// Ids of every node reachable from `roots` (roots included), each once however often it is shared,
/// in depth-first post-order: roots in the given order, operand a before operand b, children before
/// parents (a topological order). The order depends only on the roots and the structure, never on
/// ids, so every pass that walks it creates nodes in the same order whatever order model code used.
std::vector<ExprId> reachable_nodes(const Graph& graph, std::span<const ExprId> roots);

}  // namespace flightsim::sym
