// params::Params (the parameter file) as the generated solver's Params<T> aggregate, and the conversions of
// ref:: vectors to the generated solver's scalar type.
#pragma once

#include <array>
#include <cstddef>

#include "flightsim/solver.hpp"
#include "params/params.h"
#include "runtime/reference/reference.h"

namespace flightsim::test_support {

namespace detail {
template <typename T, std::size_t N>
gen::Vec<T, static_cast<int>(N)> to_vec(const std::array<double, N>& values) {
  gen::Vec<T, static_cast<int>(N)> v;
  for (std::size_t i = 0; i < N; ++i) v(static_cast<Eigen::Index>(i)) = static_cast<T>(values[i]);
  return v;
}
}  // namespace detail

/// Field-for-field copy of a parameter file into gen::Params<T> (values rounded to T). Without leg limits
/// the generated defaults are kept for leg_min/leg_max, which no solver function reads.
template <typename T>
gen::Params<T> to_generated(const params::Params& p) {
  gen::Params<T> g = gen::default_params<T>();
  g.n1 = static_cast<T>(p.n1);
  g.m1 = static_cast<T>(p.m1);
  g.n2 = static_cast<T>(p.n2);
  g.m2 = static_cast<T>(p.m2);
  g.h = static_cast<T>(p.h);
  g.gravity = static_cast<T>(p.gravity);
  g.platform_mass = static_cast<T>(p.platform_mass);
  g.platform_inertia = detail::to_vec<T>(p.platform_inertia);
  g.center_offset = detail::to_vec<T>(p.center_offset);
  g.outer_mass = static_cast<T>(p.rings[0].mass);
  g.outer_inertia = detail::to_vec<T>(p.rings[0].inertia);
  g.middle_mass = static_cast<T>(p.rings[1].mass);
  g.middle_inertia = detail::to_vec<T>(p.rings[1].inertia);
  g.inner_mass = static_cast<T>(p.rings[2].mass);
  g.inner_inertia = detail::to_vec<T>(p.rings[2].inertia);
  if (p.limits) {
    g.leg_min = static_cast<T>(p.limits->leg_min);
    g.leg_max = static_cast<T>(p.limits->leg_max);
  }
  return g;
}

/// The parameter set exactly as a float solver sees it: every value rounded to float and back, so a
/// double reference evaluated with it isolates the float solver's arithmetic error from input rounding.
inline params::Params rounded_to_float(params::Params p) {
  const auto round = [](double& value) { value = static_cast<double>(static_cast<float>(value)); };
  for (double* value : {&p.n1, &p.m1, &p.n2, &p.m2, &p.h, &p.gravity, &p.platform_mass}) round(*value);
  for (double& value : p.platform_inertia) round(value);
  for (double& value : p.center_offset) round(value);
  for (params::RingParams& ring : p.rings) {
    round(ring.mass);
    for (double& value : ring.inertia) round(value);
  }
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
