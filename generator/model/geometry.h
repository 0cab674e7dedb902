// flightsim::model - hinge points (MODEL.md "Geometry" and "General mechanisms").
#pragma once

#include <array>
#include <optional>

#include "generator/model/parameters.h"

namespace flightsim::model {

struct HingePoints {
  std::array<sym::Vector3, 6> platform;  ///< a_i in the platform frame (origin A), m
  std::array<sym::Vector3, 6> base;      ///< b_i in B, m
};

HingePoints hinge_points(const ModelParameters& p);

/// Two platform triangles that close, a_i + a_j + a_k = 0: then R_P a_k = −(R_P a_i + R_P a_j) saves the
/// products of one arm per triangle. Indices are 0-based legs.
struct ClosedTriangle {
  std::size_t first, second, closing;
};

/// The closing triangles (1, 3, 5) and (2, 4, 6) of MODEL.md's semi-regular hexagons, if they hold
/// for these hinge points: only for constant points whose sums vanish to rounding (a few ulps of the
/// largest coordinate), never assumed. Empty for symbolic points or any other layout.
std::vector<ClosedTriangle> closed_triangles(const HingePoints& hinges);

}  // namespace flightsim::model
