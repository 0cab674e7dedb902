// flightsim::sym - symbolic differentiation in forward mode over the DAG.
//
// The primitive is one Jacobian-vector product (JVP): given tangents of some symbols ("seeds"), it
// computes the tangent of every node reachable from the roots, visiting each shared node once, in
// the post-order of reachable_nodes (children before parents). Cost is linear in the number of
// reachable nodes, no matter how exponential the expression would be as a tree. Everything else is built on it:
// - derivative(f, x): a JVP with x seeded by 1;
// - jacobian(f, xs): one JVP per input;
// - time_derivative(f, rates): a JVP with each coordinate seeded by its rate symbol, the chain rule
//   d/dt f(q(t), qd(t)) = sum_i df/dq_i qd_i + df/dqd_i qdd_i. This is how rates and accelerations
//   are derived from positions, never typed in.
// Derivatives are ordinary nodes of the same graph, so they share structure with the function and
// with each other.
#pragma once

#include <map>
#include <span>
#include <vector>

#include "generator/sym/graph.h"
#include "generator/sym/matrix.h"

namespace flightsim::sym {

/// Tangents of `roots` for the given symbol tangents (symbols not in `seeds` have tangent 0).
/// Preconditions: keys of `seeds` are Symbol nodes of `graph`.
std::vector<ExprId> directional_derivative(Graph& graph, std::span<const ExprId> roots,
                                           const std::map<ExprId, ExprId>& seeds);

/// d f / d x for a symbol x.
ExprId derivative(Graph& graph, ExprId f, ExprId x);

/// Symbol -> rate symbol map, e.g. {q1 -> qd1, qd1 -> qdd1}.
using RateMap = std::map<ExprId, ExprId>;

/// d/dt of every root, with each symbol in `rates` moving at its mapped rate and all others constant.
std::vector<ExprId> time_derivative(Graph& graph, std::span<const ExprId> roots, const RateMap& rates);

/// Element-wise d/dt of a matrix expression.
template <int R, int C>
Matrix<R, C> time_derivative(const Matrix<R, C>& m, const RateMap& rates) {
  const auto derived = time_derivative(m.graph(), m.ids(), rates);
  Matrix<R, C> out(m.graph());
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.set(i, j, Expr(m.graph(), derived[static_cast<std::size_t>(i * C + j)]));
  return out;
}

inline Expr time_derivative(const Expr& e, const RateMap& rates) {
  const ExprId root = e.id();
  return {e.graph(), time_derivative(e.graph(), std::span(&root, 1), rates)[0]};
}

/// d outputs / d inputs: an M x N matrix, one JVP per input symbol.
template <int M, int N>
Matrix<M, N> jacobian(const Vector<M>& outputs, const Vector<N>& inputs) {
  Graph& graph = outputs.graph();
  Matrix<M, N> out(graph);
  for (int j = 0; j < N; ++j) {
    const std::map<ExprId, ExprId> seed{{inputs[j].id(), graph.constant(1.0)}};
    const auto column = directional_derivative(graph, outputs.ids(), seed);
    for (int i = 0; i < M; ++i) out.set(i, j, Expr(graph, column[static_cast<std::size_t>(i)]));
  }
  return out;
}

}  // namespace flightsim::sym
