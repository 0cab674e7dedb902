// flightsim::model - hinge points of the two semi-regular hexagons (MODEL.md "Geometry", eqs. 1-2 corrected).
#pragma once

#include <array>

#include "generator/model/parameters.h"

namespace flightsim::model {

struct HingePoints {
  std::array<sym::Vector3, 6> platform;  ///< a_i in the platform frame (origin A, z = 0), m
  std::array<sym::Vector3, 6> base;      ///< b_i in B (z = 0), m
};

HingePoints hinge_points(sym::Graph& graph, const ModelParameters& p);

}  // namespace flightsim::model
