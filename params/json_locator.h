// Finds the key path of the value at which a JSON text fails to parse, for error messages
// ("turntable.rings[1].mass") that the DOM parser cannot give (e.g. a number overflowing a double).
#pragma once

#include <string>
#include <string_view>

namespace flightsim::params {

/// Dotted key path ("geometry.n1", "platform.inertia[2]") of the value being read where `json_text`
/// stops parsing; "top level" if the failure is outside any object or array, "" if the text parses.
std::string failing_value_path(std::string_view json_text);

}  // namespace flightsim::params
