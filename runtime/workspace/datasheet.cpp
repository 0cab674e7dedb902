// Workspace - the datasheet (see datasheet.h).
#include "runtime/workspace/datasheet.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace flightsim::workspace {
namespace {

constexpr double kFirstBoxMargin = 1.25;  // first box: the excursions widened by a quarter
constexpr double kSmallestHalfWidth = 1e-3;

double largest_norm(const std::array<params::Point3, 6>& points) {
  double largest = 0;
  for (const params::Point3& p : points) largest = std::max(largest, std::hypot(p[0], p[1], p[2]));
  return largest;
}

// |p| <= leg_max + |b_i| + |R a_i| + h for any position p = (q1, q2, q3) with leg i no longer than leg_max.
double translation_bound(const params::Params& params) {
  return params.limits->leg_max + largest_norm(params.base_hinges) + largest_norm(params.platform_hinges) + params.h;
}

// The first box of coordinates `first`..first+2: as wide as the excursions, so that most scans need no widening.
std::array<double, 3> first_half_widths(const std::array<CoordinateExcursion, 6>& excursions, int first,
                                        const std::array<double, 3>& cap) {
  std::array<double, 3> half{};
  for (int axis = 0; axis < 3; ++axis) {
    const CoordinateExcursion& e = excursions[first + axis];
    half[axis] = std::clamp(kFirstBoxMargin * std::max(-e.min.value, e.max.value), kSmallestHalfWidth, cap[axis]);
  }
  return half;
}

}  // namespace

params::Vec6 DatasheetRequest::translation_seed() const {
  params::Vec6 pose = params::Vec6::Zero();
  pose.tail<3>() = attitude;
  return pose;
}

params::Vec6 DatasheetRequest::orientation_seed() const {
  params::Vec6 pose = params::Vec6::Zero();
  pose.head<3>() = position;
  return pose;
}

std::optional<std::string> seed_violation(const PoseEvaluator& evaluator, const params::Vec6& pose,
                                          std::string_view what) {
  const LimitMargin smallest = evaluator.limits().smallest(pose);
  if (smallest.margin >= 0) return std::nullopt;
  return fmt::format("{} (q1..q6 = {:g}, {:g}, {:g}, {:g}, {:g}, {:g}) violates {} (normalised margin {:.4g})", what,
                     pose[0], pose[1], pose[2], pose[3], pose[4], pose[5], evaluator.limits().describe(smallest, pose),
                     smallest.margin);
}

Datasheet compute_datasheet(const PoseEvaluator& evaluator, const DatasheetRequest& request,
                            const StageProgress& progress) {
  Datasheet sheet;
  sheet.excursions = single_dof_excursions(evaluator.limits(), kExcursionStep);
  auto stage = [&progress](std::string_view name) -> Progress {
    if (!progress) return {};
    return [&progress, name](std::size_t done, std::size_t total) { progress(name, done, total); };
  };
  const double reach = translation_bound(evaluator.params());
  const std::array<double, 3> translation_cap{reach, reach, reach};
  const std::array<double, 3> rotation_cap{std::numbers::pi, std::numbers::pi, std::numbers::pi};

  // Coordinates first..first+2 around `seed`, the first box from their excursions.
  auto scan = [&](const params::Vec6& seed, int first, const std::array<double, 3>& cap, std::string_view name) {
    const RegionRequest region{
        seed, {first, first + 1, first + 2}, first_half_widths(sheet.excursions, first, cap), cap, request.resolution};
    return scan_region(evaluator, region, stage(name));
  };
  const auto start = std::chrono::steady_clock::now();
  sheet.translation = scan(request.translation_seed(), 0, translation_cap, "translation workspace");
  sheet.orientation = scan(request.orientation_seed(), 3, rotation_cap, "orientation workspace");
  sheet.scan_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sheet.poses_evaluated = sheet.translation.poses_evaluated + sheet.orientation.poses_evaluated;
  return sheet;
}

}  // namespace flightsim::workspace
