// flightsim::sym - explicit-stack depth-first post-order.
#include "generator/sym/traversal.h"

#include <cstdint>

namespace flightsim::sym {
namespace {

enum class Visit : std::uint8_t { NotYet, Open, Done };

}  // namespace

std::vector<ExprId> reachable_nodes(const Graph& graph, std::span<const ExprId> roots) {
  std::vector<Visit> visit(graph.size(), Visit::NotYet);
  std::vector<ExprId> stack;
  std::vector<ExprId> order;
  for (const ExprId root : roots) {
    stack.push_back(root);
    while (!stack.empty()) {
      const ExprId id = stack.back();
      Visit& state = visit[id.value];
      if (state != Visit::NotYet) {  // Open: its operands are done now; Done: a second stack entry
        if (state == Visit::Open) order.push_back(id);
        state = Visit::Done;
        stack.pop_back();
        continue;
      }
      state = Visit::Open;  // stays on the stack until its operands are done
      const Node& node = graph.node(id);
      const int arity = traits(node.op).arity;
      if (arity == 2 && visit[node.b.value] == Visit::NotYet) stack.push_back(node.b);
      if (arity >= 1 && visit[node.a.value] == Visit::NotYet) stack.push_back(node.a);  // on top: first
    }
  }
  return order;
}

}  // namespace flightsim::sym
