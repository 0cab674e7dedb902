// A parameter file's values as the generated parameterized solver's Params<T>: each member is filled
// from the params field table entry of the same name (the generator emits Params<T> from that table).
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string_view>

#include "flightsim/solver.hpp"
#include "params/fields.h"

namespace flightsim::generated_engine {

namespace detail {

template <typename T>
void assign(T& member, std::span<const double> values) {
  if (values.size() != 1) throw std::logic_error("to_generated: a scalar member needs a one-element field");
  member = static_cast<T>(values[0]);
}

template <typename T, int N>
void assign(gen::Vec<T, N>& member, std::span<const double> values) {
  if (values.size() != N) throw std::logic_error("to_generated: member and field sizes differ");
  for (int i = 0; i < N; ++i) member(i) = static_cast<T>(values[static_cast<std::size_t>(i)]);
}

}  // namespace detail

/// `p` as gen::Params<T> (values rounded to T). Fields of an absent optional section (no leg limits)
/// keep the generated defaults, which no solver function reads.
template <typename T>
gen::Params<T> to_generated(const params::Params& p) {
  gen::Params<T> g = gen::default_params<T>();
  const auto copy = [&p](std::string_view name, auto& member) {
    const std::span<const double> values = params::values(p, name);
    if (!values.empty()) detail::assign(member, values);
  };
  copy("n1", g.n1);
  copy("m1", g.m1);
  copy("n2", g.n2);
  copy("m2", g.m2);
  copy("h", g.h);
  copy("gravity", g.gravity);
  copy("platform_mass", g.platform_mass);
  copy("platform_inertia", g.platform_inertia);
  copy("center_offset", g.center_offset);
  copy("outer_mass", g.outer_mass);
  copy("outer_inertia", g.outer_inertia);
  copy("middle_mass", g.middle_mass);
  copy("middle_inertia", g.middle_inertia);
  copy("inner_mass", g.inner_mass);
  copy("inner_inertia", g.inner_inertia);
  copy("leg_min", g.leg_min);
  copy("leg_max", g.leg_max);
  return g;
}

}  // namespace flightsim::generated_engine
