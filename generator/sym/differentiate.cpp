// flightsim::sym - the differentiation rules (one switch over Op) and the memoized JVP.
#include "generator/sym/differentiate.h"

#include <unordered_map>

#include "generator/sym/check.h"
#include "generator/sym/traversal.h"

namespace flightsim::sym {
namespace {

/// Tangent of `id` given the tangents of its operands. Each rule is the first-order expansion.
ExprId tangent_rule(Graph& g, ExprId id, ExprId da, ExprId db) {
  const Node n = g.node(id);
  switch (n.op) {
    case Op::Add: return g.make(Op::Add, da, db);  // (a+da) + (b+db) = a+b + (da+db)
    case Op::Sub: return g.make(Op::Sub, da, db);  // (a+da) - (b+db) = a-b + (da-db)
    case Op::Mul:                                  // (a+da)(b+db) ≈ ab + (da b + a db)
      return g.make(Op::Add, g.make(Op::Mul, da, n.b), g.make(Op::Mul, n.a, db));
    case Op::Div:  // (a+da)/(b+db) ≈ a/b + (da - (a/b) db) (1/b)
      // 1/b is one node shared by every direction of a Jacobian: one division instead of one per column.
      return g.make(Op::Mul, g.make(Op::Sub, da, g.make(Op::Mul, id, db)), g.make(Op::Div, g.constant(1.0), n.b));
    case Op::Neg: return g.make(Op::Neg, da);  // -(a+da) = -a - da
    case Op::IntPow: {                         // (a+da)^n ≈ a^n + n (a^(n-1) da)
      // The constant stays outermost, so sums of such terms factor (n x + n y = n (x + y)).
      const int exponent = static_cast<int>(n.payload);
      return g.make(Op::Mul, g.constant(exponent), g.make(Op::Mul, g.int_pow(n.a, exponent - 1), da));
    }
    case Op::Sqrt:  // sqrt(a+da) ≈ sqrt(a) + da (0.5 / sqrt(a))
      return g.make(Op::Mul, da, g.make(Op::Div, g.constant(0.5), id));
    case Op::Sin: return g.make(Op::Mul, g.make(Op::Cos, n.a), da);                   // sin(a+da) ≈ sin a + cos a da
    case Op::Cos: return g.make(Op::Neg, g.make(Op::Mul, g.make(Op::Sin, n.a), da));  // cos(a+da) ≈ cos a - sin a da
    case Op::CopySign: {  // copysign(a+da, b) ≈ copysign(a, b) + sgn(a) sgn(b) da
      const ExprId one = g.constant(1.0);
      const ExprId signs = g.make(Op::Mul, g.make(Op::CopySign, one, n.a), g.make(Op::CopySign, one, n.b));
      return g.make(Op::Mul, signs, da);
    }
    case Op::Constant:
    case Op::Symbol: break;
  }
  FLIGHTSIM_CHECK(false, "tangent_rule called on a leaf");
  return {};
}

}  // namespace

std::vector<ExprId> directional_derivative(Graph& graph, std::span<const ExprId> roots,
                                           const std::map<ExprId, ExprId>& seeds) {
  const ExprId zero = graph.constant(0.0);
  const std::vector<ExprId> order = reachable_nodes(graph, roots);
  // The nonzero tangents by node. Sparse: a Jacobian calls this once per column, and a table the size
  // of the whole graph each time cost more than the rules (callgrind).
  std::unordered_map<std::uint32_t, ExprId> tangent;
  tangent.reserve(order.size());
  const auto tangent_of = [&tangent, zero](ExprId id) {
    const auto found = tangent.find(id.value);
    return found == tangent.end() ? zero : found->second;
  };
  for (const ExprId id : order) {
    const Node node = graph.node(id);
    if (node.op == Op::Constant) continue;
    if (node.op == Op::Symbol) {
      const auto seed = seeds.find(id);
      if (seed != seeds.end()) tangent.emplace(id.value, seed->second);
      continue;
    }
    const int arity = traits(node.op).arity;
    const ExprId da = tangent_of(node.a);
    const ExprId db = arity == 2 ? tangent_of(node.b) : zero;
    if (da == zero && db == zero) continue;  // constant along this direction
    tangent.emplace(id.value, tangent_rule(graph, id, da, db));
  }
  std::vector<ExprId> result;
  result.reserve(roots.size());
  for (const ExprId root : roots) result.push_back(tangent_of(root));
  return result;
}

ExprId derivative(Graph& graph, ExprId f, ExprId x) {
  FLIGHTSIM_CHECK(graph.node(x).op == Op::Symbol, "derivative: x must be a symbol");
  return directional_derivative(graph, std::span(&f, 1), {{x, graph.constant(1.0)}})[0];
}

std::vector<ExprId> time_derivative(Graph& graph, std::span<const ExprId> roots, const RateMap& rates) {
  for ([[maybe_unused]] const auto& [coordinate, rate] : rates) {
    FLIGHTSIM_CHECK(graph.node(coordinate).op == Op::Symbol, "time_derivative: rate map keys must be symbols");
  }
  return directional_derivative(graph, roots, rates);
}

}  // namespace flightsim::sym
