// flightsim::codegen - user-facing generator errors (bad spec, template key, CLI flag); exit code 2.
#pragma once

#include <stdexcept>

namespace flightsim::codegen {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flightsim::codegen
