// Output - workspace.json of `flightsim workspace`: the datasheet as one JSON object (INTERFACE.md).
#pragma once

#include <string>

#include "runtime/workspace/datasheet.h"

namespace flightsim {

/// What the datasheet was computed for, as the outputs name it.
struct DatasheetLabels {
  std::string params;  ///< "built-in defaults" or the parameter file
};

/// The JSON text: "excursions" {"q1": {"min", "max", "min_limit", "max_limit"}, ...} (m, rad),
/// "translation_volume" (m³) and "orientation_volume" (rad³) with their "..._error", one object per
/// workspace (box, cells, worst condition and its pose), "poses_evaluated", "poses_per_second".
/// A κ of infinity (a singular pose inside, no condition limit stated) is written as null.
std::string workspace_json(const workspace::Datasheet& sheet, const workspace::DatasheetRequest& request,
                           const DatasheetLabels& labels);

}  // namespace flightsim
