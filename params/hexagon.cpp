// Hinge-point hexagons: MODEL.md "Geometry" table, k = √3/6.
#include "params/hexagon.h"

#include <cmath>

namespace flightsim::params {
namespace {
const double kK = std::sqrt(3.0) / 6.0;
}  // namespace

PlanarHexagon platform_hexagon(double n1, double m1) {
  // MODEL.md "Geometry", column a_i.
  return {{{kK * (2 * n1 + m1), m1 / 2},
           {kK * (m1 - n1), (m1 + n1) / 2},
           {-kK * (n1 + 2 * m1), n1 / 2},
           {-kK * (n1 + 2 * m1), -n1 / 2},
           {kK * (m1 - n1), -(m1 + n1) / 2},
           {kK * (2 * n1 + m1), -m1 / 2}}};
}

PlanarHexagon base_hexagon(double n2, double m2) {
  // MODEL.md "Geometry", column b_i (first y is n2/2, erratum 1).
  return {{{kK * (n2 + 2 * m2), n2 / 2},
           {kK * (n2 - m2), (m2 + n2) / 2},
           {-kK * (2 * n2 + m2), m2 / 2},
           {-kK * (2 * n2 + m2), -m2 / 2},
           {kK * (n2 - m2), -(m2 + n2) / 2},
           {kK * (n2 + 2 * m2), -n2 / 2}}};
}

}  // namespace flightsim::params
