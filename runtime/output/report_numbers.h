// Output - how the report's sections print numbers: six significant digits for values, eight for times.
#pragma once

#include <string>

#include <fmt/format.h>

namespace flightsim::report_numbers {

inline std::string num(double v) { return fmt::format("{:.6g}", v); }

/// A sample time in s: eight digits keep 1 ms steps of a 50 s run distinct.
inline std::string secs(double t) { return fmt::format("{:.8g}", t); }

}  // namespace flightsim::report_numbers
