// Where flightsim-codegen finds its templates when --templates is not given.
#pragma once

#include <string>

namespace flightsim::generator {

/// ../share/flightsim/templates next to the running executable (an installed prefix, and the build
/// tree, which mirrors that layout). Derived at run time, so a moved build or install still works.
std::string default_templates_dir();

}  // namespace flightsim::generator
