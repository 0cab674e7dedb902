// flightsim::sym - memoized rebuild with replacements.
#include "generator/sym/substitute.h"

#include "generator/sym/traversal.h"

namespace flightsim::sym {

std::vector<ExprId> substitute(Graph& graph, std::span<const ExprId> roots, const Substitution& replacements) {
  const std::vector<ExprId> order = reachable_nodes(graph, roots);
  std::vector<ExprId> rebuilt(graph.size());
  for (const ExprId id : order) {
    const Node node = graph.node(id);
    switch (node.op) {
      case Op::Constant: rebuilt[id.value] = id; break;
      case Op::Symbol: {
        const auto found = replacements.find(id);
        rebuilt[id.value] = found == replacements.end() ? id : found->second;
        break;
      }
      case Op::IntPow: rebuilt[id.value] = graph.int_pow(rebuilt[node.a.value], static_cast<int>(node.payload)); break;
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::Neg:
      case Op::Sqrt:
      case Op::Sin:
      case Op::Cos:
      case Op::CopySign: {
        const bool binary = traits(node.op).arity == 2;
        rebuilt[id.value] = graph.make(node.op, rebuilt[node.a.value], binary ? rebuilt[node.b.value] : ExprId{});
        break;
      }
    }
  }
  std::vector<ExprId> result;
  result.reserve(roots.size());
  for (const ExprId root : roots) result.push_back(rebuilt[root.value]);
  return result;
}

}  // namespace flightsim::sym
