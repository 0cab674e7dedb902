// A ref::Mechanism (e.g. a random one of tests/reference/random_mechanism.h) as the parameter set that
// describes it, so that generated solvers and the CLI's engines can be run on it.
#pragma once

#include <string>

#include "params/params.h"
#include "runtime/reference/mechanism.h"

namespace flightsim::test_support {

/// A parameter set holding exactly `mech` (hinge points, no hexagon; rings named "ring 1", ...).
/// Precondition: `mech` has a platform body.
inline params::Params params_of(const ref::Mechanism& mech) {
  params::Params p;
  const auto point = [](const params::Vec3& v) { return params::Point3{v.x(), v.y(), v.z()}; };
  const auto entries = [](const params::Mat3& j) {
    return params::InertiaEntries{j(0, 0), j(1, 1), j(2, 2), j(0, 1), j(0, 2), j(1, 2)};
  };
  for (std::size_t i = 0; i < 6; ++i) {
    p.base_hinges[i] = point(mech.base_hinges[i]);
    p.platform_hinges[i] = point(mech.platform_hinges[i]);
  }
  p.h = mech.h;
  p.gravity = mech.gravity;
  p.platform =
      params::PlatformParams{mech.platform->mass, entries(mech.platform->inertia), point(mech.platform->com_offset)};
  p.center_offset = point(mech.center_offset);
  for (std::size_t k = 0; k < mech.rings.size(); ++k) {
    const ref::Ring& ring = mech.rings[k];
    p.rings.push_back({"ring " + std::to_string(k + 1), point(ring.axis), ring.body.mass, entries(ring.body.inertia),
                       point(ring.body.com_offset)});
  }
  return p;
}

}  // namespace flightsim::test_support
