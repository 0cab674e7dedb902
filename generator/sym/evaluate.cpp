// flightsim::sym - the interpreter.
#include "generator/sym/evaluate.h"

#include "generator/sym/check.h"
#include "generator/sym/traversal.h"

namespace flightsim::sym {

std::vector<double> evaluate(const Graph& graph, std::span<const ExprId> roots, const Bindings& bindings) {
  std::vector<double> value(graph.size(), 0.0);
  for (const ExprId id : reachable_nodes(graph, roots)) {
    const Node& node = graph.node(id);
    switch (node.op) {
      case Op::Constant: value[id.value] = node.payload; break;
      case Op::Symbol: {
        const auto bound = bindings.find(id);
        if (bound == bindings.end()) throw Error("evaluate: symbol '" + graph.symbol_name(id) + "' has no value");
        value[id.value] = bound->second;
        break;
      }
      case Op::IntPow: value[id.value] = evaluate_op(Op::IntPow, value[node.a.value], node.payload); break;
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::Neg:
      case Op::Sqrt:
      case Op::Sin:
      case Op::Cos:
      case Op::CopySign: value[id.value] = evaluate_op(node.op, value[node.a.value], value[node.b.value]); break;
    }
  }
  std::vector<double> result;
  result.reserve(roots.size());
  for (const ExprId root : roots) result.push_back(value[root.value]);
  return result;
}

}  // namespace flightsim::sym
