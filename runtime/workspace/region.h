// Workspace - one constant-orientation or constant-position workspace: the grid scan, the connected
// region around its seed pose, its volume with an error estimate and its worst conditioning.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "params/value_types.h"
#include "runtime/workspace/grid.h"
#include "runtime/workspace/pose_evaluation.h"

namespace flightsim::workspace {

/// What to scan: three pose coordinates varied around `seed` (the other three held at its values).
struct RegionRequest {
  params::Vec6 seed = params::Vec6::Zero();
  std::array<int, 3> coordinates{};      ///< 0-based pose coordinates, e.g. {0, 1, 2} for q1..q3
  std::array<double, 3> initial_half{};  ///< first box: seed ± these (> 0)
  std::array<double, 3> cap{};           ///< the box never extends beyond seed ± these
  int resolution = 0;                    ///< grid points per axis of the final box (>= 3)
};

struct RegionScan {
  Grid3 grid;
  params::Vec6 seed = params::Vec6::Zero();
  std::vector<PoseEvaluation> samples;  ///< one per grid point
  std::vector<std::uint8_t> region;     ///< 1 for the points connected to the seed's point, all inside
  std::size_t points_inside = 0;        ///< in the region
  std::size_t boundary = 0;             ///< region points with a neighbour outside it
  double volume = 0;                    ///< points_inside × cell volume (m³ or rad³)
  /// boundary × cell volume: each cell the boundary crosses may be anywhere from empty to full.
  double volume_error = 0;
  bool capped = false;         ///< the region reaches a side of the box at its cap (volume counted within it)
  double worst_condition = 0;  ///< largest κ over the region
  params::Vec6 worst_pose = params::Vec6::Zero();
  std::size_t poses_evaluated = 0;  ///< over every box tried
};

/// Scans `request`'s box; while the region touches a side not yet at its cap, widens that side
/// 1.6-fold (up to the cap) and scans again. Precondition: the seed is inside every limit.
RegionScan scan_region(const PoseEvaluator& evaluator, const RegionRequest& request, const Progress& progress);

}  // namespace flightsim::workspace
