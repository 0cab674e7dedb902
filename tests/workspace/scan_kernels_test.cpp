// Tests - ScanKernels' own contract (its values are checked against Limits through PoseEvaluator in
// pose_evaluation_test.cpp and kernel by kernel in tests/crosscheck/workspace_margin_test.cpp).
#include "runtime/workspace/scan_kernels.h"

#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "params/params.h"

namespace flightsim::workspace {
namespace {

TEST_CASE("ScanKernels: an output span of another length than the poses throws") {
  const ScanKernels kernels(params::default_params());
  const std::vector<params::Vec6> poses(5, params::Vec6::Zero());
  std::vector<LimitMargin> margins(4);
  std::vector<double> inverse(6);
  CHECK_THROWS_AS(kernels.geometric_margins(poses, margins, {}), std::invalid_argument);
  CHECK_THROWS_AS(kernels.inverse_conditions(poses, inverse, {}), std::invalid_argument);
}

TEST_CASE("ScanKernels: home is inside with the default stroke margin, 1 / kappa in (0, 1]") {
  const ScanKernels kernels(params::default_params());
  const std::vector<params::Vec6> poses(3, params::Vec6::Zero());
  std::vector<LimitMargin> margins(3);
  std::vector<double> inverse(3);
  kernels.geometric_margins(poses, margins, {});
  kernels.inverse_conditions(poses, inverse, {});
  for (std::size_t k = 0; k < poses.size(); ++k) {
    CHECK(margins[k].margin > 0);
    CHECK(margins[k].index >= 0);
    CHECK(margins[k].index < 6);  // the default file states the stroke only
    CHECK(inverse[k] > 0);
    CHECK(inverse[k] <= 1);
  }
}

}  // namespace
}  // namespace flightsim::workspace
