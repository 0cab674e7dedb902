// flightsim::model - the assembly-mode margin (see assembly_mode.h).
#include "generator/model/assembly_mode.h"

#include <map>
#include <vector>

#include "generator/model/geometry.h"
#include "generator/sym/substitute.h"

namespace flightsim::model {
namespace {

/// Determinant of rows row..5 of `m` restricted to the columns in `columns` (a bit set), by Laplace
/// expansion along the first row with every minor built once: 6·2^5 products for the 6x6 instead of
/// 720 terms, and no pivoting, so no branch.
sym::Expr minor(const sym::Matrix<6, 6>& m, int row, unsigned columns, std::map<unsigned, sym::Expr>& memo) {
  if (row == 6) return sym::constant(m.graph(), 1.0);
  if (const auto found = memo.find(columns); found != memo.end()) return found->second;
  sym::Expr sum = sym::constant(m.graph(), 0.0);
  int position = 0;  // index of column `col` among the remaining ones: the cofactor's sign
  for (int col = 0; col < 6; ++col) {
    const unsigned bit = 1u << col;
    if ((columns & bit) == 0) continue;
    const sym::Expr term = m(row, col) * minor(m, row + 1, columns & ~bit, memo);
    sum = position % 2 == 0 ? sum + term : sum - term;
    ++position;
  }
  memo.emplace(columns, sum);
  return sum;
}

sym::Expr determinant(const sym::Matrix<6, 6>& m) {
  std::map<unsigned, sym::Expr> memo;
  return minor(m, 0, 0x3Fu, memo);
}

/// min(a, b) = a − max(a − b, 0) with max(d, 0) = (d + |d|) / 2: exact when a <= b; otherwise
/// a − fl(a − b), which has the sign of b or is 0. So the result is never positive when min(a, b) < 0
/// and never negative when min(a, b) > 0: a sign test on it can only err towards "on the border".
sym::Expr branch_free_min(const sym::Expr& a, const sym::Expr& b) {
  const sym::Expr d = a - b;
  return a - 0.5 * (d + sym::copysign(d, sym::constant(a.graph(), 1.0)));
}

/// `e` at the home pose q1..q6 = 0.
sym::Expr at_home(sym::Graph& g, const Coordinates& c, const sym::Expr& e) {
  sym::Substitution home;
  for (std::size_t i = 0; i < 6; ++i) home.emplace(c.q[i].id(), g.constant(0.0));
  const std::vector<sym::ExprId> root{e.id()};
  return {g, sym::substitute(g, root, home).front()};
}

}  // namespace

sym::Expr assembly_mode_margin(sym::Graph& g, const ModelParameters& p, const Coordinates& c, const Legs& legs) {
  sym::Matrix<6, 6> lines(g);
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const sym::Vector3 moment = sym::cross(legs.arm[k], legs.unit[k]);
    for (int j = 0; j < 3; ++j) {
      lines.set(i, j, legs.unit[k][j]);
      lines.set(i, 3 + j, moment[j]);
    }
  }
  const sym::Expr det = determinant(lines);
  sym::Expr margin = det / at_home(g, c, det);
  const HingePoints hinges = hinge_points(p);
  const sym::Expr height = platform_position(p, c)[2];
  for (std::size_t i = 0; i < 6; ++i) {
    const sym::Expr rise = height + legs.arm[i][2] - hinges.base[i][2];  // l_i,z
    margin = branch_free_min(margin, rise / at_home(g, c, rise));
  }
  const sym::Expr facing = body_frames(p, c).platform.rotation(2, 2);
  return branch_free_min(margin, facing);
}

}  // namespace flightsim::model
