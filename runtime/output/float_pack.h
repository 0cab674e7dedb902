// Output - numbers packed for a web page: IEEE float32, little-endian, base64 (RFC 4648, padded).
//
// A float32 keeps 24 significant bits: a length of 1 m to 6e-8 m, far below what a screen shows, at
// 5.3 characters per number instead of the CSV's ~19; the browser unpacks it into a Float32Array.
#pragma once

#include <span>
#include <string>

namespace flightsim {

/// `values` rounded to float32 (round to nearest) and base64-encoded.
std::string float32_base64(std::span<const double> values);

}  // namespace flightsim
