// Output - a value of a run and the time it occurs, the unit of every extreme the report states.
#pragma once

namespace flightsim {

/// A value and the sample time where it occurs.
struct Extreme {
  double value = 0.0;
  double t = 0.0;  ///< s
};

}  // namespace flightsim
