// Workspace - a regular grid over a box in three of the six pose coordinates, and its connected regions.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "params/value_types.h"

namespace flightsim::workspace {

/// `points` grid points per axis, evenly spaced from min to max inclusive, over the pose coordinates
/// `coordinates` (0-based: 0..2 are q1..q3 in m, 3..5 are q4..q6 in rad); the other three coordinates
/// are those of the pose the grid is laid through. Each point stands for the cell of one step around it.
struct Grid3 {
  std::array<int, 3> coordinates{};
  std::array<double, 3> min{};
  std::array<double, 3> max{};
  int points = 0;  ///< per axis, >= 2

  double step(int axis) const { return (max[axis] - min[axis]) / (points - 1); }
  double value(int axis, int i) const { return min[axis] + step(axis) * i; }
  std::size_t size() const { return static_cast<std::size_t>(points) * points * points; }
  /// Point (i, j, k) of axes 0, 1, 2; axis 0 varies fastest.
  std::size_t index(int i, int j, int k) const { return (static_cast<std::size_t>(k) * points + j) * points + i; }
  std::array<int, 3> cell(std::size_t index) const;
  /// The product of the three steps (m³ or rad³).
  double cell_volume() const { return step(0) * step(1) * step(2); }
  /// `through` with its three grid coordinates set to those of point `index`.
  params::Vec6 pose(const params::Vec6& through, std::size_t index) const;
  /// The grid point nearest to `pose`'s grid coordinates (clamped into the box).
  std::size_t nearest(const params::Vec6& pose) const;
};

/// The points connected to `seed` through face neighbours (6-connectivity) that are all `inside`;
/// empty-handed (all 0) when the seed itself is not inside. `inside` has grid.size() entries.
std::vector<std::uint8_t> connected_component(const Grid3& grid, const std::vector<std::uint8_t>& inside,
                                              std::size_t seed);

/// Points of `region` with a face neighbour outside it (or on the grid's border): the cells the
/// region's boundary may cross.
std::size_t boundary_points(const Grid3& grid, const std::vector<std::uint8_t>& region);

/// Which sides of the box `region` touches: [axis][0] the min side, [axis][1] the max side.
std::array<std::array<bool, 2>, 3> touched_sides(const Grid3& grid, const std::vector<std::uint8_t>& region);

}  // namespace flightsim::workspace
