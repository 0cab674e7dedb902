// flightsim::sym - infix debug printer (for test failure messages and error reports).
#pragma once

#include <string>

#include "generator/sym/graph.h"

namespace flightsim::sym {

/// Infix text of `id`. Shared subexpressions beyond `max_nodes` printed nodes are abbreviated as
/// `#id`, so the text stays short even for expressions that are exponential as trees.
std::string to_string(const Graph& graph, ExprId id, int max_nodes = 200);

}  // namespace flightsim::sym
