// The compiled generated solvers, one per ring count (generated_variant.h). Each is defined in its own
// translation unit made from variant.cpp.in: three rings from the committed generated/flightsim/
// solver.hpp, 0, 1 and 2 rings from headers generated at build time (runtime/CMakeLists.txt).
#pragma once

#include "runtime/engine/generated_variant.h"

namespace flightsim::generated_engine {

Variant variant_with_0_rings();
Variant variant_with_1_rings();
Variant variant_with_2_rings();
Variant variant_with_3_rings();

}  // namespace flightsim::generated_engine
