// Workspace - a machine's datasheet: single-DOF excursions, the constant-orientation and the
// constant-position workspaces with their volumes and worst conditioning, and the scan speed.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "params/value_types.h"
#include "runtime/workspace/excursions.h"
#include "runtime/workspace/pose_evaluation.h"
#include "runtime/workspace/region.h"

namespace flightsim::workspace {

/// Largest step (m or rad) of the excursion search before bisection: 1 mm and 1 mrad.
inline constexpr double kExcursionStep = 1e-3;

/// Grid points per axis of each workspace's box by default: the default machine's datasheet then
/// takes a few seconds on two cores.
inline constexpr int kDefaultResolution = 41;
/// Fewer points per axis leave too few cells across a workspace for a volume worth reporting.
inline constexpr int kMinResolution = 5;

struct DatasheetRequest {
  params::Vec3 attitude = params::Vec3::Zero();  ///< q4..q6 (rad) of the constant-orientation workspace
  params::Vec3 position = params::Vec3::Zero();  ///< q1..q3 (m) of the constant-position workspace
  int resolution = kDefaultResolution;           ///< grid points per axis (>= kMinResolution)

  /// The seed of the translation workspace: position 0 (home) at `attitude`.
  params::Vec6 translation_seed() const;
  /// The seed of the orientation workspace: `position` at attitude 0.
  params::Vec6 orientation_seed() const;
};

struct Datasheet {
  std::array<CoordinateExcursion, 6> excursions;
  RegionScan translation;           ///< q1..q3 at the request's attitude, m³
  RegionScan orientation;           ///< q4..q6 at the request's position, rad³
  std::size_t poses_evaluated = 0;  ///< by both scans
  double scan_seconds = 0;          ///< wall time of both scans
  double poses_per_second() const { return scan_seconds > 0 ? static_cast<double>(poses_evaluated) / scan_seconds : 0; }
};

/// Reports the progress of the stage named (e.g. "translation workspace").
using StageProgress = std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

/// Why a pose cannot seed a workspace: "<what> (q = ...) violates <limit>"; nullopt when it is inside.
std::optional<std::string> seed_violation(const PoseEvaluator& evaluator, const params::Vec6& pose,
                                          std::string_view what);

/// The datasheet. Preconditions: home and both seeds are inside every limit (seed_violation), and
/// request.resolution >= kMinResolution.
Datasheet compute_datasheet(const PoseEvaluator& evaluator, const DatasheetRequest& request,
                            const StageProgress& progress);

}  // namespace flightsim::workspace
