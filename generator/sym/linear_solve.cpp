// flightsim::sym - unrolled Householder QR and LDL^T over expression nodes.
#include "generator/sym/linear_solve.h"

#include <utility>

namespace flightsim::sym::detail {
namespace {

struct Ops {
  Graph& g;
  ExprId add(ExprId a, ExprId b) const { return g.make(Op::Add, a, b); }
  ExprId sub(ExprId a, ExprId b) const { return g.make(Op::Sub, a, b); }
  ExprId mul(ExprId a, ExprId b) const { return g.make(Op::Mul, a, b); }
  ExprId div(ExprId a, ExprId b) const { return g.make(Op::Div, a, b); }
  /// Sum of `terms` (at least one) as a balanced tree: the additions of a running sum, on a dependency
  /// chain of ceil(log2 n) instead of n - 1 (the solves are the critical path of the functions that call them).
  ExprId sum(std::vector<ExprId> terms) const {
    while (terms.size() > 1) {
      std::vector<ExprId> halved;
      for (std::size_t i = 0; i + 1 < terms.size(); i += 2) halved.push_back(add(terms[i], terms[i + 1]));
      if (terms.size() % 2 == 1) halved.push_back(terms.back());
      terms = std::move(halved);
    }
    return terms.front();
  }
};

}  // namespace

std::vector<ExprId> householder_solve(Graph& graph, int n, std::vector<ExprId> a, std::vector<ExprId> b) {
  const Ops op{graph};
  const auto at = [&a, n](int r, int c) -> ExprId& { return a[static_cast<std::size_t>(r * n + c)]; };
  const auto bt = [&b](int r) -> ExprId& { return b[static_cast<std::size_t>(r)]; };
  std::vector<ExprId> diagonal(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    if (k == n - 1) {
      diagonal[static_cast<std::size_t>(k)] = at(k, k);
      break;
    }
    // Reflector H = I - v v^T / beta maps column k below the diagonal onto alpha e_k, with
    // alpha = -sign(x0) |x| so that v0 = x0 - alpha never cancels.
    std::vector<ExprId> squares;
    for (int i = k; i < n; ++i) squares.push_back(graph.int_pow(at(i, k), 2));
    const ExprId norm_sq = op.sum(squares);
    const ExprId alpha = graph.make(Op::Neg, graph.make(Op::CopySign, graph.make(Op::Sqrt, norm_sq), at(k, k)));
    const ExprId v0 = op.sub(at(k, k), alpha);
    const ExprId beta = op.mul(alpha, graph.make(Op::Neg, v0));  // v^T v / 2 = alpha (alpha - x0) >= 0
    const ExprId inv_beta = op.div(graph.constant(1.0), beta);   // one division per reflector
    const auto reflect = [&](auto&& element) {
      std::vector<ExprId> products{op.mul(v0, element(k))};
      for (int i = k + 1; i < n; ++i) products.push_back(op.mul(at(i, k), element(i)));
      const ExprId w = op.mul(op.sum(products), inv_beta);
      element(k) = op.sub(element(k), op.mul(w, v0));
      for (int i = k + 1; i < n; ++i) element(i) = op.sub(element(i), op.mul(w, at(i, k)));
    };
    for (int j = k + 1; j < n; ++j) reflect([&](int r) -> ExprId& { return at(r, j); });
    reflect([&](int r) -> ExprId& { return bt(r); });
    diagonal[static_cast<std::size_t>(k)] = alpha;
  }
  // Back substitution with R (upper triangle of the reflected matrix, diagonal alphas). x is found
  // from the last entry up, so each row subtracts its terms in that order: all but the newest x_j are
  // subtracted while x_(i+1) is still being computed. The diagonal above the last row is known long
  // before x, so its reciprocals take the divisions off that chain.
  std::vector<ExprId> x(static_cast<std::size_t>(n));
  for (int i = n - 1; i >= 0; --i) {
    ExprId rhs = bt(i);
    for (int j = n - 1; j > i; --j) rhs = op.sub(rhs, op.mul(at(i, j), x[static_cast<std::size_t>(j)]));
    const ExprId d = diagonal[static_cast<std::size_t>(i)];
    x[static_cast<std::size_t>(i)] = i == n - 1 ? op.div(rhs, d) : op.mul(rhs, op.div(graph.constant(1.0), d));
  }
  return x;
}

std::vector<ExprId> ldlt_solve(Graph& graph, int n, const std::vector<ExprId>& a, std::vector<ExprId> b) {
  const Ops op{graph};
  const auto at = [&a, n](int r, int c) { return a[static_cast<std::size_t>(r * n + c)]; };
  const auto idx = [](int i) { return static_cast<std::size_t>(i); };
  std::vector<ExprId> l(idx(n * n), graph.constant(0.0));  // unit lower triangle, row-major
  std::vector<ExprId> d(idx(n));
  std::vector<ExprId> inv_d(idx(n));
  for (int j = 0; j < n; ++j) {
    // d_j = A_jj - sum_k L_jk^2 d_k ;  L_ij = (A_ij - sum_k L_ik L_jk d_k) / d_j
    ExprId dj = at(j, j);
    for (int k = 0; k < j; ++k) dj = op.sub(dj, op.mul(graph.int_pow(l[idx(j * n + k)], 2), d[idx(k)]));
    d[idx(j)] = dj;
    inv_d[idx(j)] = op.div(graph.constant(1.0), dj);  // one division per pivot, reused n - j times
    for (int i = j + 1; i < n; ++i) {
      ExprId s = at(i, j);
      for (int k = 0; k < j; ++k) s = op.sub(s, op.mul(op.mul(l[idx(i * n + k)], l[idx(j * n + k)]), d[idx(k)]));
      l[idx(i * n + j)] = op.mul(s, inv_d[idx(j)]);
    }
  }
  // L y = b, D z = y, L^T x = z.
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < i; ++k) b[idx(i)] = op.sub(b[idx(i)], op.mul(l[idx(i * n + k)], b[idx(k)]));
  for (int i = 0; i < n; ++i) b[idx(i)] = op.mul(b[idx(i)], inv_d[idx(i)]);
  // Each substitution subtracts the entries in the order they are found, the newest last (as above).
  for (int i = n - 1; i >= 0; --i)
    for (int k = n - 1; k > i; --k) b[idx(i)] = op.sub(b[idx(i)], op.mul(l[idx(k * n + i)], b[idx(k)]));
  return b;
}

}  // namespace flightsim::sym::detail
