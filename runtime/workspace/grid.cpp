// Workspace - grid points and the flood fill of a region (see grid.h).
#include "runtime/workspace/grid.h"

#include <algorithm>
#include <cmath>

namespace flightsim::workspace {

std::array<int, 3> Grid3::cell(std::size_t index) const {
  const auto n = static_cast<std::size_t>(points);
  return {static_cast<int>(index % n), static_cast<int>(index / n % n), static_cast<int>(index / (n * n))};
}

params::Vec6 Grid3::pose(const params::Vec6& through, std::size_t index) const {
  params::Vec6 result = through;
  const std::array<int, 3> c = cell(index);
  for (int axis = 0; axis < 3; ++axis) result[coordinates[axis]] = value(axis, c[axis]);
  return result;
}

std::size_t Grid3::nearest(const params::Vec6& pose) const {
  std::array<int, 3> c{};
  for (int axis = 0; axis < 3; ++axis) {
    const double position = (pose[coordinates[axis]] - min[axis]) / step(axis);
    c[axis] = std::clamp(static_cast<int>(std::lround(position)), 0, points - 1);
  }
  return index(c[0], c[1], c[2]);
}

namespace {

// Calls visit(neighbour index) for each face neighbour of `index` inside the grid; returns how many
// of the six faces lie on the grid's border.
template <typename Visit>
int for_each_neighbour(const Grid3& grid, std::size_t index, Visit&& visit) {
  const std::array<int, 3> c = grid.cell(index);
  int border = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (const int delta : {-1, 1}) {
      std::array<int, 3> n = c;
      n[axis] += delta;
      if (n[axis] < 0 || n[axis] >= grid.points) {
        ++border;
        continue;
      }
      visit(grid.index(n[0], n[1], n[2]));
    }
  }
  return border;
}

}  // namespace

std::vector<std::uint8_t> connected_component(const Grid3& grid, const std::vector<std::uint8_t>& inside,
                                              std::size_t seed) {
  std::vector<std::uint8_t> region(grid.size(), 0);
  if (inside[seed] == 0) return region;
  std::vector<std::size_t> pending{seed};
  region[seed] = 1;
  while (!pending.empty()) {
    const std::size_t current = pending.back();
    pending.pop_back();
    for_each_neighbour(grid, current, [&](std::size_t n) {
      if (inside[n] != 0 && region[n] == 0) {
        region[n] = 1;
        pending.push_back(n);
      }
    });
  }
  return region;
}

std::size_t boundary_points(const Grid3& grid, const std::vector<std::uint8_t>& region) {
  std::size_t count = 0;
  for (std::size_t index = 0; index < region.size(); ++index) {
    if (region[index] == 0) continue;
    bool outside_neighbour = false;
    const int border = for_each_neighbour(grid, index, [&](std::size_t n) { outside_neighbour |= region[n] == 0; });
    if (outside_neighbour || border > 0) ++count;
  }
  return count;
}

std::array<std::array<bool, 2>, 3> touched_sides(const Grid3& grid, const std::vector<std::uint8_t>& region) {
  std::array<std::array<bool, 2>, 3> touched{};
  for (std::size_t index = 0; index < region.size(); ++index) {
    if (region[index] == 0) continue;
    const std::array<int, 3> c = grid.cell(index);
    for (int axis = 0; axis < 3; ++axis) {
      touched[axis][0] = touched[axis][0] || c[axis] == 0;
      touched[axis][1] = touched[axis][1] || c[axis] == grid.points - 1;
    }
  }
  return touched;
}

}  // namespace flightsim::workspace
