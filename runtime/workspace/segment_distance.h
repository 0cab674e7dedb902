// Shortest distance between two line segments in 3-D (the leg-clearance test of MODEL.md "Workspace").
#pragma once

#include "params/value_types.h"

namespace flightsim::workspace {

/// min |x − y| over x on [p0, p1] and y on [q0, q1] (m). Closed form, robust for parallel and nearly
/// parallel segments and for segments of zero length: the result is the smallest of five distances
/// between actual points of the two segments (each endpoint against the other segment, and the
/// common perpendicular's feet when they lie inside both), so rounding can only make it a few ulps
/// larger, never smaller by more than that, and no division by a vanishing determinant enters it.
double segment_distance(const params::Vec3& p0, const params::Vec3& p1, const params::Vec3& q0, const params::Vec3& q1);

}  // namespace flightsim::workspace
