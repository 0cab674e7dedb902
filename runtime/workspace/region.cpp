// Workspace - scanning one workspace (see region.h).
#include "runtime/workspace/region.h"

#include <algorithm>
#include <cmath>

namespace flightsim::workspace {
namespace {

constexpr double kGrowth = 1.6;    // widening factor of a side the region touches
constexpr int kMaxWidenings = 12;  // 1.6^12 ≈ 280: from any sensible first guess to the cap

struct Extent {
  std::array<double, 3> below{};  // seed − min per axis (> 0)
  std::array<double, 3> above{};  // max − seed per axis (> 0)
};

Grid3 grid_of(const RegionRequest& request, const Extent& extent) {
  Grid3 grid;
  grid.coordinates = request.coordinates;
  grid.points = request.resolution;
  for (int axis = 0; axis < 3; ++axis) {
    const double centre = request.seed[request.coordinates[axis]];
    grid.min[axis] = centre - extent.below[axis];
    grid.max[axis] = centre + extent.above[axis];
  }
  return grid;
}

void summarise(RegionScan& scan) {
  scan.points_inside = 0;
  scan.worst_condition = 0;
  for (std::size_t i = 0; i < scan.region.size(); ++i) {
    if (scan.region[i] == 0) continue;
    ++scan.points_inside;
    // A singular pose inside the limits (κ = ∞, no condition limit stated) is the worst there is.
    if (!(scan.samples[i].condition <= scan.worst_condition)) {
      scan.worst_condition = scan.samples[i].condition;
      scan.worst_pose = scan.grid.pose(scan.seed, i);
    }
  }
  scan.boundary = boundary_points(scan.grid, scan.region);
  scan.volume = static_cast<double>(scan.points_inside) * scan.grid.cell_volume();
  scan.volume_error = static_cast<double>(scan.boundary) * scan.grid.cell_volume();
}

}  // namespace

RegionScan scan_region(const PoseEvaluator& evaluator, const RegionRequest& request, const Progress& progress) {
  Extent extent{request.initial_half, request.initial_half};
  RegionScan scan;
  scan.seed = request.seed;
  for (int widening = 0;; ++widening) {
    scan.grid = grid_of(request, extent);
    std::vector<params::Vec6> poses(scan.grid.size());
    for (std::size_t i = 0; i < poses.size(); ++i) poses[i] = scan.grid.pose(request.seed, i);
    scan.samples = evaluate_poses(evaluator, poses, progress);
    scan.poses_evaluated += poses.size();
    std::vector<std::uint8_t> inside(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) inside[i] = scan.samples[i].inside() ? 1 : 0;
    scan.region = connected_component(scan.grid, inside, scan.grid.nearest(request.seed));
    const auto touched = touched_sides(scan.grid, scan.region);
    bool widened = false;
    scan.capped = false;
    for (int axis = 0; axis < 3; ++axis) {
      for (double* side : {&extent.below[axis], &extent.above[axis]}) {
        const bool touches = touched[axis][side == &extent.below[axis] ? 0 : 1];
        if (!touches) continue;
        if (*side >= request.cap[axis]) {
          scan.capped = true;
        } else if (widening < kMaxWidenings) {
          *side = std::min(request.cap[axis], *side * kGrowth);
          widened = true;
        } else {
          scan.capped = true;  // not widened any further: the volume counts the box only
        }
      }
    }
    if (!widened) break;
  }
  summarise(scan);
  return scan;
}

}  // namespace flightsim::workspace
