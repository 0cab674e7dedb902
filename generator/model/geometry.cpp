// flightsim::model - hinge points and the closure test of the hexagon shortcut.
#include "generator/model/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flightsim::model {

HingePoints hinge_points(const ModelParameters& p) { return HingePoints{p.platform_hinges, p.base_hinges}; }

std::vector<ClosedTriangle> closed_triangles(const HingePoints& hinges) {
  const sym::Graph& g = hinges.platform[0].graph();
  double largest = 0.0;
  for (const sym::Vector3& a : hinges.platform) {
    for (int r = 0; r < 3; ++r) {
      if (!g.is_constant(a[r].id())) return {};
      largest = std::max(largest, std::abs(g.constant_value(a[r].id())));
    }
  }
  // Summing three coordinates of magnitude <= largest rounds by at most 2 ulps of 3 * largest; the
  // shortcut then changes an arm by no more than rounding of its own products would.
  const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * largest;
  const auto closes = [&](std::size_t i, std::size_t j, std::size_t k) {
    for (int r = 0; r < 3; ++r) {
      const double sum = g.constant_value(hinges.platform[i][r].id()) + g.constant_value(hinges.platform[j][r].id()) +
                         g.constant_value(hinges.platform[k][r].id());
      if (std::abs(sum) > tolerance) return false;
    }
    return true;
  };
  std::vector<ClosedTriangle> out;
  if (closes(0, 2, 4)) out.push_back({0, 2, 4});  // a_1 + a_3 + a_5 = 0
  if (closes(3, 5, 1)) out.push_back({3, 5, 1});  // a_2 + a_4 + a_6 = 0
  return out;
}

}  // namespace flightsim::model
