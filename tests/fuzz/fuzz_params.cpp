// Fuzz - libFuzzer target for params::parse_params (parameter files). The checks live in
// fuzz_inputs.cpp, which the corpus replay test runs too: a crash here is a broken promise.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static_cast<void>(flightsim::fuzz::fuzz_params(std::string_view(reinterpret_cast<const char*>(data), size)));
  return 0;
}
