// Output - report.md of `flightsim workspace`: the datasheet as a designer reads it (also printed).
#pragma once

#include <string>

#include "runtime/output/workspace_json.h"
#include "runtime/workspace/datasheet.h"

namespace flightsim {

/// Markdown: the excursion table with the limit that stops each direction, both workspace volumes
/// with their error estimates and boxes, the worst condition number and where, and the scan speed.
std::string workspace_report(const workspace::Datasheet& sheet, const workspace::DatasheetRequest& request,
                             const DatasheetLabels& labels);

}  // namespace flightsim
