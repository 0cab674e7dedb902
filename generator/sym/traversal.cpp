// flightsim::sym - explicit-stack reachability.
#include "generator/sym/traversal.h"

#include <algorithm>

namespace flightsim::sym {

std::vector<ExprId> reachable_nodes(const Graph& graph, std::span<const ExprId> roots) {
  std::vector<bool> seen(graph.size(), false);
  std::vector<ExprId> stack(roots.begin(), roots.end());
  std::vector<ExprId> found;
  while (!stack.empty()) {
    const ExprId id = stack.back();
    stack.pop_back();
    if (seen[id.value]) continue;
    seen[id.value] = true;
    found.push_back(id);
    const Node& node = graph.node(id);
    const int arity = traits(node.op).arity;
    if (arity >= 1) stack.push_back(node.a);
    if (arity == 2) stack.push_back(node.b);
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace flightsim::sym
