// Output - the 3-D picture of the mechanism (base, legs, platform, three rings) at a few instants.
//
// Geometry only: the points come from ref::Mechanism's hinges, ref::body_motion's rotations and the turntable
// centre c (MODEL.md "Geometry", "Kinematics"). Rings are circles drawn as ring_drawing.h says.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "params/params.h"
#include "runtime/motion/sampling.h"

namespace flightsim {

/// Parts drawn per instant, in this order; one gnuplot data set (index) each.
inline constexpr int kMechanismParts = 6;  // base, legs, platform, outer, middle, inner

/// Indices of the samples to draw: those nearest to 1/8, 3/8, 5/8, 7/8 of the run (distinct, sorted).
/// Precondition: sample_count >= 1.
std::vector<std::size_t> mechanism_instants(std::size_t sample_count);

/// Axis-aligned box around everything drawn, m.
struct ViewBox {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0, z_min = 0, z_max = 0;
};

/// gnuplot data (m) for the chosen samples: data set kMechanismParts·n + part for the n-th instant;
/// polylines as "x y z" lines, except the legs: one "x y z dx dy dz" line each (plot `with vectors`).
/// Also returns the box around all points.
struct MechanismData {
  std::string text;
  ViewBox box;
};
MechanismData mechanism_data(const params::Params& params, std::span<const Sample> samples,
                             std::span<const std::size_t> instants);

}  // namespace flightsim
