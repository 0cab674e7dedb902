// flightsim::model - the hinge-point table of MODEL.md.
#include "generator/model/geometry.h"

#include <cmath>

namespace flightsim::model {

HingePoints hinge_points(sym::Graph& g, const ModelParameters& p) {
  const double k = std::sqrt(3.0) / 6.0;
  const sym::Expr zero = sym::constant(g, 0.0);
  const auto point = [&](const sym::Expr& x, const sym::Expr& y) { return sym::Vector3(g, {x, y, zero}); };
  const sym::Expr &n1 = p.n1, &m1 = p.m1, &n2 = p.n2, &m2 = p.m2;
  // MODEL.md table; erratum 1: b_1.y is n2/2 (the paper prints m2/2).
  return HingePoints{
      {point(k * (2.0 * n1 + m1), m1 / 2.0), point(k * (m1 - n1), (m1 + n1) / 2.0),
       point(-k * (n1 + 2.0 * m1), n1 / 2.0), point(-k * (n1 + 2.0 * m1), -n1 / 2.0),
       point(k * (m1 - n1), -(m1 + n1) / 2.0), point(k * (2.0 * n1 + m1), -m1 / 2.0)},
      {point(k * (n2 + 2.0 * m2), n2 / 2.0), point(k * (n2 - m2), (m2 + n2) / 2.0),
       point(-k * (2.0 * n2 + m2), m2 / 2.0), point(-k * (2.0 * n2 + m2), -m2 / 2.0),
       point(k * (n2 - m2), -(m2 + n2) / 2.0), point(k * (n2 + 2.0 * m2), -n2 / 2.0)},
  };
}

}  // namespace flightsim::model
