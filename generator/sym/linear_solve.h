// flightsim::sym - small dense linear solves written as straight-line symbolic code.
//
// The solves become ordinary nodes, so emitted code contains them as branch-free arithmetic, shares
// subexpressions with whatever built the matrix, and is fixed-size by construction.
// - householder_solve: general square systems. Householder QR without pivoting is backward stable
//   for any nonsingular matrix, and the only data-dependent choice it needs (the sign of each
//   reflector, picked to avoid cancellation) is a copysign, which is branch-free. LU would need
//   row pivoting for stability, i.e. comparisons and selects.
// - ldlt_solve: symmetric positive definite systems (mass matrices). LDL^T needs no pivoting for
//   SPD matrices and no square roots; it reads only the lower triangle.
// Singular input yields Inf/NaN; deciding singularity is the caller's job (runtime/, not here).
#pragma once

#include <vector>

#include "generator/sym/matrix.h"

namespace flightsim::sym {

namespace detail {
std::vector<ExprId> householder_solve(Graph& graph, int n, std::vector<ExprId> a_row_major, std::vector<ExprId> b);
std::vector<ExprId> ldlt_solve(Graph& graph, int n, const std::vector<ExprId>& a_row_major, std::vector<ExprId> b);
}  // namespace detail

/// x with A x = b, by Householder QR (A general, nonsingular).
template <int N>
Vector<N> householder_solve(const Matrix<N, N>& a, const Vector<N>& b) {
  const auto& ai = a.ids();
  const auto& bi = b.ids();
  const auto x = detail::householder_solve(a.graph(), N, {ai.begin(), ai.end()}, {bi.begin(), bi.end()});
  Vector<N> out(a.graph());
  for (int i = 0; i < N; ++i) out.set(i, Expr(a.graph(), x[static_cast<std::size_t>(i)]));
  return out;
}

/// x with A x = b, by LDL^T (A symmetric positive definite; only its lower triangle is read).
template <int N>
Vector<N> ldlt_solve(const Matrix<N, N>& a, const Vector<N>& b) {
  const auto& ai = a.ids();
  const auto& bi = b.ids();
  const auto x = detail::ldlt_solve(a.graph(), N, {ai.begin(), ai.end()}, {bi.begin(), bi.end()});
  Vector<N> out(a.graph());
  for (int i = 0; i < N; ++i) out.set(i, Expr(a.graph(), x[static_cast<std::size_t>(i)]));
  return out;
}

}  // namespace flightsim::sym
