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

/// A vector or matrix member from the field's values in column-major order (a point list's points are
/// the columns).
template <typename T, int R, int C>
void assign(Eigen::Matrix<T, R, C>& member, std::span<const double> values) {
  if (values.size() != static_cast<std::size_t>(R * C))
    throw std::logic_error("to_generated: member and field sizes differ");
  for (int i = 0; i < R * C; ++i) member(i % R, i / R) = static_cast<T>(values[static_cast<std::size_t>(i)]);
}

}  // namespace detail

/// `defaults` (one generated solver's Params<T>) with every field of `p` written over it, member by
/// member through that solver's field visitor (found by argument-dependent lookup, so this serves every
/// generated variant). An optional limit `p` does not state becomes 0, which workspace_margin reads as
/// "not stated"; the fields of an absent leg-limits section keep the generated defaults (no margin is
/// meaningful without leg limits). Precondition: `p` has the variant's ring count.
template <typename GeneratedParams>
GeneratedParams filled_from(const params::Params& p, GeneratedParams defaults) {
  for_each_field(defaults, [&p](std::string_view name, auto& member) {
    const std::span<const double> values = params::values(p, name);
    const params::Field& field = params::field(name);
    if (!values.empty()) {
      detail::assign(member, values);
    } else if (p.limits && field.optional && field.key.starts_with("limits.")) {
      const double not_stated = 0.0;
      detail::assign(member, std::span<const double>(&not_stated, 1));
    }
  });
  return defaults;
}

/// `p` as the committed three-ring solver's gen::Params<T> (values rounded to T).
template <typename T>
gen::Params<T> to_generated(const params::Params& p) {
  return filled_from(p, gen::default_params<T>());
}

}  // namespace flightsim::generated_engine
