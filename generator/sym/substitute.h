// flightsim::sym - substitution of symbols by expressions (e.g. baking parameters as constants).
#pragma once

#include <map>
#include <span>
#include <vector>

#include "generator/sym/graph.h"

namespace flightsim::sym {

/// Symbol -> replacement expression.
using Substitution = std::map<ExprId, ExprId>;

/// `roots` rebuilt with every symbol in `replacements` replaced. Rebuilding goes through
/// Graph::make, so replacing parameters by constants folds everything that becomes constant.
/// Each reachable node is rebuilt once (memoized), so the cost is linear in the DAG size.
std::vector<ExprId> substitute(Graph& graph, std::span<const ExprId> roots, const Substitution& replacements);

}  // namespace flightsim::sym
