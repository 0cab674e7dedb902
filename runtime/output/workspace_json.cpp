// Output - workspace.json (see workspace_json.h).
#include "runtime/output/workspace_json.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace flightsim {
namespace {

using Json = nlohmann::ordered_json;

Json finite_or_null(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json vector_json(const auto& v) {
  Json list = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) list.push_back(v[i]);
  return list;
}

Json region_json(const workspace::RegionScan& scan, const char* unit) {
  Json box_min = Json::array(), box_max = Json::array(), steps = Json::array(), coordinates = Json::array();
  for (int axis = 0; axis < 3; ++axis) {
    coordinates.push_back("q" + std::to_string(scan.grid.coordinates[axis] + 1));
    box_min.push_back(scan.grid.min[axis]);
    box_max.push_back(scan.grid.max[axis]);
    steps.push_back(scan.grid.step(axis));
  }
  Json j;
  j["coordinates"] = coordinates;
  j["seed"] = vector_json(scan.seed);
  j["volume"] = scan.volume;
  j["volume_error"] = scan.volume_error;
  j["unit"] = unit;
  j["points_per_axis"] = scan.grid.points;
  j["box_min"] = box_min;
  j["box_max"] = box_max;
  j["step"] = steps;
  j["points_inside"] = scan.points_inside;
  j["boundary_points"] = scan.boundary;
  j["capped"] = scan.capped;
  j["worst_condition"] = finite_or_null(scan.worst_condition);
  j["worst_condition_pose"] = vector_json(scan.worst_pose);
  return j;
}

}  // namespace

std::string workspace_json(const workspace::Datasheet& sheet, const workspace::DatasheetRequest& request,
                           const DatasheetLabels& labels) {
  Json j;
  j["parameters"] = labels.params;
  j["attitude"] = vector_json(request.attitude);
  j["position"] = vector_json(request.position);
  j["resolution"] = request.resolution;
  Json excursions;
  for (int c = 0; c < 6; ++c) {
    const workspace::CoordinateExcursion& e = sheet.excursions[c];
    excursions["q" + std::to_string(c + 1)] = {
        {"min", e.min.value}, {"max", e.max.value}, {"min_limit", e.min.limit}, {"max_limit", e.max.limit}};
  }
  j["excursions"] = excursions;
  j["translation_volume"] = sheet.translation.volume;
  j["translation_volume_error"] = sheet.translation.volume_error;
  j["orientation_volume"] = sheet.orientation.volume;
  j["orientation_volume_error"] = sheet.orientation.volume_error;
  j["translation_workspace"] = region_json(sheet.translation, "m^3");
  j["orientation_workspace"] = region_json(sheet.orientation, "rad^3");
  j["poses_evaluated"] = sheet.poses_evaluated;
  j["scan_seconds"] = sheet.scan_seconds;
  j["poses_per_second"] = sheet.poses_per_second();
  return j.dump(2) + "\n";
}

}  // namespace flightsim
