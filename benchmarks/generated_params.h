// Benchmarks - a parameter file's values (ref::Params) as the generated solver's Params<double>.
#pragma once

#include "flightsim/solver.hpp"
#include "runtime/params/params.h"

namespace flightsim::bench {

/// Field for field copy into gen::Params (INTERFACE.md order); leg limits stay the generated defaults
/// when the file has none (the solver functions do not read them).
inline gen::Params<double> to_generated(const ref::Params& p) {
  const auto entries = [](const auto& values) {
    Eigen::Matrix<double, static_cast<int>(std::tuple_size_v<std::decay_t<decltype(values)>>), 1> v;
    for (std::size_t i = 0; i < values.size(); ++i) v(static_cast<Eigen::Index>(i)) = values[i];
    return v;
  };
  gen::Params<double> g = gen::default_params<double>();
  g.n1 = p.n1;
  g.m1 = p.m1;
  g.n2 = p.n2;
  g.m2 = p.m2;
  g.h = p.h;
  g.gravity = p.gravity;
  g.platform_mass = p.platform_mass;
  g.platform_inertia = entries(p.platform_inertia);
  g.center_offset = entries(p.center_offset);
  g.outer_mass = p.rings[0].mass;
  g.outer_inertia = entries(p.rings[0].inertia);
  g.middle_mass = p.rings[1].mass;
  g.middle_inertia = entries(p.rings[1].inertia);
  g.inner_mass = p.rings[2].mass;
  g.inner_inertia = entries(p.rings[2].inertia);
  if (p.limits) {
    g.leg_min = p.limits->leg_min;
    g.leg_max = p.limits->leg_max;
  }
  return g;
}

}  // namespace flightsim::bench
