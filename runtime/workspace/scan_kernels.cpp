// Workspace - the generated scan kernels behind ScanKernels (see scan_kernels.h).
#include "runtime/workspace/scan_kernels.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "runtime/batch/evaluate_batch.h"
#include "runtime/batch/packet.h"
#include "runtime/engine/generated_params.h"
#include "workspace_scan_kernels.hpp"

namespace flightsim::workspace {
namespace {

namespace kernels = gen_workspace_scan;

// Lanes per packet: the long geometric and Jacobi kernels on one vector register per value (two doubles
// in the CLI's plain x86-64 build: with two registers per value they spill and ran about half as fast,
// with one lane 1.6-1.9 x slower), the short stroke kernel on two (measured: RESULTS.md, "Workspace scans").
constexpr int kLongKernelLanes = batch::kRegisterLanes<double>;
constexpr int kStrokeLanes = 2 * kLongKernelLanes;

template <int N>
using ParamsOf = kernels::Params<batch::Packet<double, N>>;

/// (margin, limit) of one of the margin kernels, read back from its exact-integer index.
LimitMargin limit_margin(const Eigen::Vector2d& value) {
  return {value(0), std::isfinite(value(1)) ? static_cast<int>(value(1)) : -1};
}

void check_sizes(std::size_t poses, std::size_t out, const char* function) {
  if (poses != out) throw std::invalid_argument(std::string("ScanKernels::") + function + ": one result per pose");
}

}  // namespace

struct ScanKernels::Bound {
  bool stroke_only;
  ParamsOf<kStrokeLanes> stroke;
  ParamsOf<kLongKernelLanes> long_kernels;
};

ScanKernels::ScanKernels(const params::Params& params) {
  params::Params hexapod = params;  // the limits are the Stewart platform's: drop the rings
  hexapod.rings.clear();
  const kernels::Params<double> values = generated_engine::filled_from(hexapod, kernels::default_params<double>());
  const params::LegLimits& limits = *params.limits;
  bound_ = std::make_shared<const Bound>(
      Bound{!limits.base_joint_angle && !limits.platform_joint_angle && !limits.leg_diameter,
            batch::broadcast<batch::Packet<double, kStrokeLanes>>(values),
            batch::broadcast<batch::Packet<double, kLongKernelLanes>>(values)});
}

void ScanKernels::geometric_margins(std::span<const params::Vec6> poses, std::span<LimitMargin> out,
                                    const batch::Options& options) const {
  check_sizes(poses.size(), out.size(), "geometric_margins");
  std::vector<Eigen::Vector2d> values(poses.size());
  const Bound& b = *bound_;
  if (b.stroke_only) {
    batch::evaluate_batch<kStrokeLanes>(
        batch::inputs(poses), batch::outputs(values), options,
        [&b](const auto& pose, auto& v) { kernels::stroke_margin(b.stroke, pose, v(0), v(1)); });
  } else {
    batch::evaluate_batch<kLongKernelLanes>(
        batch::inputs(poses), batch::outputs(values), options,
        [&b](const auto& pose, auto& v) { kernels::geometric_margin(b.long_kernels, pose, v(0), v(1)); });
  }
  for (std::size_t k = 0; k < poses.size(); ++k) out[k] = limit_margin(values[k]);
}

void ScanKernels::inverse_conditions(std::span<const params::Vec6> poses, std::span<double> out,
                                     const batch::Options& options) const {
  check_sizes(poses.size(), out.size(), "inverse_conditions");
  std::vector<Eigen::Matrix<double, 1, 1>> values(poses.size());
  const Bound& b = *bound_;
  batch::evaluate_batch<kLongKernelLanes>(
      batch::inputs(poses), batch::outputs(values), options,
      [&b](const auto& pose, auto& v) { v(0) = kernels::inverse_condition(b.long_kernels, pose); });
  for (std::size_t k = 0; k < poses.size(); ++k) out[k] = values[k](0);
}

}  // namespace flightsim::workspace
