// Leg-length limit check shared by ik, fk, id and fd (see leg_limit_check.h).
#include "runtime/cli/leg_limit_check.h"

#include <fmt/format.h>

namespace flightsim::cli {

std::optional<std::string> describe_leg_limit_violations(const params::Vec6& legs,
                                                         const std::optional<params::LegLimits>& limits) {
  if (!limits) {
    return std::nullopt;
  }
  std::string message;
  for (Eigen::Index i = 0; i < legs.size(); ++i) {
    const double length = legs[i];
    std::string violation;
    if (length < limits->leg_min) {
      violation = fmt::format("leg {} length {} m < leg_min {} m", i + 1, length, limits->leg_min);
    } else if (length > limits->leg_max) {
      violation = fmt::format("leg {} length {} m > leg_max {} m", i + 1, length, limits->leg_max);
    } else {
      continue;
    }
    message += message.empty() ? violation : "; " + violation;
  }
  if (message.empty()) {
    return std::nullopt;
  }
  return message;
}

}  // namespace flightsim::cli
