// params::Params (the parameter file) as the generated solver's Params<T> aggregate, and the conversions of
// ref:: vectors to the generated solver's scalar type.
#pragma once

#include <array>
#include <cstddef>

#include "flightsim/solver.hpp"
#include "params/fields.h"
#include "params/params.h"
#include "runtime/engine/generated_params.h"
#include "runtime/reference/reference.h"

namespace flightsim::test_support {

using generated_engine::to_generated;

/// The parameter set exactly as a float solver sees it: every value rounded to float and back, so a
/// double reference evaluated with it isolates the float solver's arithmetic error from input rounding.
inline params::Params rounded_to_float(params::Params p) {
  for (const params::Field& field : params::fields())
    for (double& value : field.values(p)) value = static_cast<double>(static_cast<float>(value));
  return p;
}

/// A double vector rounded to float (the float solver's input) ...
template <int N>
Eigen::Matrix<float, N, 1> to_float(const Eigen::Matrix<double, N, 1>& v) {
  return v.template cast<float>();
}

/// ... and that float vector as the exactly equal double vector (the reference's input).
template <int N>
Eigen::Matrix<double, N, 1> to_double(const Eigen::Matrix<float, N, 1>& v) {
  return v.template cast<double>();
}

}  // namespace flightsim::test_support
