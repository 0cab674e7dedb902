// Motion - a Run: what every motion source produces and every output (CSV, report, figures) reads.
#pragma once

#include <vector>

#include "runtime/motion/sampling.h"

namespace flightsim {

/// The samples of one run on a grid and, when the source tracks a reference motion (the closed loop),
/// the tracking error of each sample.
struct Run {
  std::vector<Sample> samples;
  /// Empty, or one per sample: e = q_ref − q (m for q1..q3, rad for q4..q(6+n)).
  std::vector<params::VecQ> tracking_errors;
  bool has_tracking() const { return !tracking_errors.empty(); }
};

}  // namespace flightsim
