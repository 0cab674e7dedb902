// Output - viewer_bundle() of a binary built with -DFLIGHTSIM_VIEWER=OFF.
#include "runtime/output/viewer_bundle.h"

namespace flightsim {

std::optional<ViewerBundle> viewer_bundle() { return std::nullopt; }

}  // namespace flightsim
