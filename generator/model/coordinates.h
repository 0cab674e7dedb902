// flightsim::model - the generalised coordinates q1..q(6+n) and their rates as symbols (MODEL.md
// "Generalised coordinates", "General mechanisms").
#pragma once

#include <vector>

#include "generator/sym/differentiate.h"
#include "generator/sym/matrix.h"

namespace flightsim::model {

/// q (m, rad), q̇ and q̈ of a machine with n rings as symbols q1..q(6+n), qd1.., qdd1.., and the
/// chain-rule map {q_i -> qd_i, qd_i -> qdd_i} that time_derivative uses to derive rates from positions.
struct Coordinates {
  std::vector<sym::Expr> q;
  std::vector<sym::Expr> qd;
  std::vector<sym::Expr> qdd;
  sym::RateMap rates;

  int count() const { return static_cast<int>(q.size()); }
};

Coordinates make_coordinates(sym::Graph& graph, int ring_count);

/// Entries first..first+N-1 of `v` as a vector (e.g. the pose q1..q6, or its rates).
template <int N>
sym::Vector<N> vector_part(const std::vector<sym::Expr>& v, int first = 0) {
  sym::Vector<N> out(v.at(0).graph());
  for (int i = 0; i < N; ++i) out.set(i, v.at(static_cast<std::size_t>(first + i)));
  return out;
}

}  // namespace flightsim::model
