// Hinge-point hexagons of platform and base (MODEL.md "Geometry", paper eqs. 1–2 corrected).
// The single definition of the table: the parameter validator and the numeric reference both use it.
#pragma once

#include <array>

namespace flightsim::params {

/// Six planar points (x, y) in m, in leg order i = 1..6 (index 0..5).
using PlanarHexagon = std::array<std::array<double, 2>, 6>;

/// Platform hinge points a_i in the platform frame (z = 0). n1 long side, m1 short side (m), both > 0.
/// Sides alternate: a6a1 = a2a3 = a4a5 = m1, a1a2 = a3a4 = a5a6 = n1.
PlanarHexagon platform_hexagon(double n1, double m1);

/// Base hinge points b_i in B (z = 0). n2 long side, m2 short side (m), both > 0.
/// Sides alternate: b6b1 = b2b3 = b4b5 = n2, b1b2 = b3b4 = b5b6 = m2 (MODEL.md erratum 1: y1 = n2/2).
PlanarHexagon base_hexagon(double n2, double m2);

}  // namespace flightsim::params
