// Tests - workspace grids: indices and poses, the flood fill keeps only the seed's piece, boundary
// and touched sides.
#include "runtime/workspace/grid.h"

#include <catch2/catch.hpp>

namespace flightsim::workspace {
namespace {

Grid3 unit_grid(int points) { return {{0, 1, 2}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, points}; }

// Points within `radius` of `centre` (grid units) are inside.
void add_ball(const Grid3& grid, std::vector<std::uint8_t>& inside, std::array<int, 3> centre, int radius) {
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::array<int, 3> c = grid.cell(i);
    int d2 = 0;
    for (int axis = 0; axis < 3; ++axis) d2 += (c[axis] - centre[axis]) * (c[axis] - centre[axis]);
    if (d2 <= radius * radius) inside[i] = 1;
  }
}

std::size_t count(const std::vector<std::uint8_t>& region) {
  std::size_t n = 0;
  for (const std::uint8_t r : region) n += r;
  return n;
}

TEST_CASE("a grid point's index, cell and pose agree, axis 0 fastest", "[workspace][grid]") {
  const Grid3 grid{{3, 4, 5}, {-1.0, -2.0, -3.0}, {1.0, 2.0, 3.0}, 5};
  CHECK(grid.step(0) == 0.5);
  CHECK(grid.cell_volume() == 0.5 * 1.0 * 1.5);
  const std::size_t index = grid.index(1, 2, 3);
  CHECK(index == 1 + 5 * (2 + 5 * 3));
  CHECK(grid.cell(index) == std::array<int, 3>{1, 2, 3});
  params::Vec6 through;
  through << 0.1, 0.2, 0.3, 9, 9, 9;
  const params::Vec6 pose = grid.pose(through, index);
  CHECK(pose.head<3>() == through.head<3>());
  CHECK(pose[3] == -0.5);
  CHECK(pose[4] == 0.0);
  CHECK(pose[5] == 1.5);
  CHECK(grid.nearest(pose) == index);
}

TEST_CASE("the flood fill keeps the seed's piece and drops a disconnected one", "[workspace][grid]") {
  const Grid3 grid = unit_grid(21);
  std::vector<std::uint8_t> inside(grid.size(), 0);
  add_ball(grid, inside, {5, 10, 10}, 3);
  const std::size_t one_ball = count(inside);
  add_ball(grid, inside, {15, 10, 10}, 3);  // 4 points of gap between the two balls
  REQUIRE(count(inside) == 2 * one_ball);
  const std::vector<std::uint8_t> region = connected_component(grid, inside, grid.index(5, 10, 10));
  CHECK(count(region) == one_ball);
  CHECK(region[grid.index(15, 10, 10)] == 0);
  // A one-point bridge joins them.
  for (int i = 8; i <= 12; ++i) inside[grid.index(i, 10, 10)] = 1;
  CHECK(count(connected_component(grid, inside, grid.index(5, 10, 10))) == 2 * one_ball + 3);
}

TEST_CASE("a seed outside gives an empty region; diagonal neighbours are not connected", "[workspace][grid]") {
  const Grid3 grid = unit_grid(5);
  std::vector<std::uint8_t> inside(grid.size(), 0);
  inside[grid.index(1, 1, 1)] = 1;
  inside[grid.index(2, 2, 1)] = 1;
  CHECK(count(connected_component(grid, inside, grid.index(0, 0, 0))) == 0);
  CHECK(count(connected_component(grid, inside, grid.index(1, 1, 1))) == 1);
}

TEST_CASE("boundary points and touched sides", "[workspace][grid]") {
  const Grid3 grid = unit_grid(9);
  std::vector<std::uint8_t> cube(grid.size(), 0);
  for (int k = 2; k <= 4; ++k)
    for (int j = 2; j <= 4; ++j)
      for (int i = 2; i <= 8; ++i) cube[grid.index(i, j, k)] = 1;  // 7 x 3 x 3, reaching the max side of axis 0
  CHECK(boundary_points(grid, cube) == 7 * 9 - 5);  // all but the 5 interior points (i = 3..7, j = k = 3)
  const auto sides = touched_sides(grid, cube);
  CHECK_FALSE(sides[0][0]);
  CHECK(sides[0][1]);
  CHECK_FALSE(sides[1][0]);
  CHECK_FALSE(sides[1][1]);
  CHECK_FALSE(sides[2][1]);
}

}  // namespace
}  // namespace flightsim::workspace
