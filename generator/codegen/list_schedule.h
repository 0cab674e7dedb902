// flightsim::codegen - the list scheduler behind Schedule::latency (schedule.h): a segment's nodes in
// an order that starts the longest chains of latencies first, within a budget of live values.
#pragma once

#include <vector>

#include "generator/sym/graph.h"

namespace flightsim::codegen {

/// `nodes` (one segment's nodes in depth-first post-order, every operand before its users) reordered:
/// of the nodes whose operands are computed, the next is the one with the longest chain of latencies
/// from it to the end of the segment (ties: the earlier in post-order), so that long chains start
/// first and the short work fills the gaps. From 16 live values on, the one that frees the most of
/// them (then the longest chain); from 64 on, the one that frees the most, then the earliest in
/// post-order (depth first). A sin or cos is followed by its partner of the same argument. The
/// order depends on the graph's structure only, never on ExprIds.
std::vector<sym::ExprId> latency_order(const sym::Graph& graph, const std::vector<sym::ExprId>& nodes);

}  // namespace flightsim::codegen
