// Workspace - the generated kernels the scans evaluate poses with: stroke_margin, geometric_margin
// and inverse_condition of a runtime-parameter solver generated at build time (runtime/CMakeLists.txt),
// on SIMD packets and the threads of batch::Options.
#pragma once

#include <memory>
#include <span>

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/batch/options.h"
#include "runtime/workspace/limits.h"

namespace flightsim::workspace {

/// One parameter file's values bound to the scan kernels. The limits are those of the Stewart platform
/// alone, so one hexapod solver serves every ring count.
class ScanKernels {
 public:
  /// Precondition: `params` states limits (PoseEvaluator checks it).
  explicit ScanKernels(const params::Params& params);

  /// The smallest margin over every stated limit but the condition number, and its index, per pose:
  /// stroke_margin when the file states only the stroke, geometric_margin otherwise (the same margins and
  /// ties as Limits::smallest without limit kConditionLimit).
  void geometric_margins(std::span<const params::Vec6> poses, std::span<LimitMargin> out,
                         const batch::Options& options) const;

  /// 1 / κ per pose, σ_min / σ_max of the scaled twist Jacobian (0 at a singularity). Both functions
  /// throw std::invalid_argument unless `out` holds poses.size() values.
  void inverse_conditions(std::span<const params::Vec6> poses, std::span<double> out,
                          const batch::Options& options) const;

 private:
  struct Bound;
  std::shared_ptr<const Bound> bound_;
};

}  // namespace flightsim::workspace
