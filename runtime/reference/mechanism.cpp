// mechanism_of: the parameter file's layout resolved to the reference's Mechanism.
#include "runtime/reference/mechanism.h"

#include "params/hexagon.h"

namespace flightsim::ref {

Mat3 inertia_tensor(const InertiaEntries& e) {
  Mat3 j;
  j << e[0], e[3], e[4],  //
      e[3], e[1], e[5],   //
      e[4], e[5], e[2];
  return j;
}

Mechanism mechanism_of(const params::Params& params) {
  Mechanism mech;
  // MODEL.md "Geometry": the planar hexagon tables, lifted to z = 0.
  const params::PlanarHexagon a = params::platform_hexagon(params.n1, params.m1);
  const params::PlanarHexagon b = params::base_hexagon(params.n2, params.m2);
  for (std::size_t i = 0; i < 6; ++i) {
    mech.platform_hinges[i] = Vec3(a[i][0], a[i][1], 0.0);
    mech.base_hinges[i] = Vec3(b[i][0], b[i][1], 0.0);
  }
  mech.h = params.h;
  mech.gravity = params.gravity;
  mech.platform = MassProperties{params.platform_mass, inertia_tensor(params.platform_inertia), Vec3::Zero()};
  mech.center_offset = Vec3(params.center_offset[0], params.center_offset[1], params.center_offset[2]);
  // Today's files: three rings about x, y, z with their mass centres at C.
  const std::array<Vec3, 3> axes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (std::size_t k = 0; k < params.rings.size(); ++k) {
    const params::RingParams& ring = params.rings[k];
    mech.rings.push_back(Ring{axes[k], MassProperties{ring.mass, inertia_tensor(ring.inertia), Vec3::Zero()}});
  }
  return mech;
}

}  // namespace flightsim::ref
