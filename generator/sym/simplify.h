// flightsim::sym - explicit, non-local simplification that construction-time rewrites cannot do.
//
// Only one rule so far, added because the model needs it: the Pythagorean identity
// sin(x)^2 + cos(x)^2 = 1. Differentiating a rotation and multiplying by its transpose (the angular
// velocity of an elementary rotation, [w]x = dR/dt R^T) yields c^2 qd + s^2 qd, which only this
// identity reduces to qd. The pass works on a polynomial normal form (sum of monomials in "atoms":
// symbols, sin, cos and any other non-polynomial node), so it is meant for small expressions.
#pragma once

#include <span>
#include <vector>

#include "generator/sym/graph.h"
#include "generator/sym/matrix.h"

namespace flightsim::sym {

/// Roots rewritten with sin(x)^2 + cos(x)^2 = 1 applied wherever sin(x) and cos(x)^2 meet in a
/// polynomial (cos(x)^2 is eliminated in favour of 1 - sin(x)^2). Expressions whose normal form,
/// or a product on the way to it, would exceed `max_terms` monomials are returned unchanged. The
/// result equals the input for all real values of the symbols.
std::vector<ExprId> simplify_trig(Graph& graph, std::span<const ExprId> roots, int max_terms = 256);

template <int R, int C>
Matrix<R, C> simplify_trig(const Matrix<R, C>& m) {
  const auto simplified = simplify_trig(m.graph(), m.ids());
  Matrix<R, C> out(m.graph());
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.set(i, j, Expr(m.graph(), simplified[static_cast<std::size_t>(i * C + j)]));
  return out;
}

}  // namespace flightsim::sym
