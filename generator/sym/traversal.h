// flightsim::sym - reachability over the DAG with an explicit stack (a deep graph cannot overflow it).
#pragma once

#include <span>
#include <vector>

#include "generator/sym/graph.h"

namespace flightsim::sym {

/// Ids of every node reachable from `roots` (roots included), in ascending id order, which is a
/// topological order (children first). Each node appears once however often it is shared.
std::vector<ExprId> reachable_nodes(const Graph& graph, std::span<const ExprId> roots);

}  // namespace flightsim::sym
