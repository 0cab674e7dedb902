// mechanism_of: the parameter file's layout resolved to the reference's Mechanism.
#include "runtime/reference/mechanism.h"

namespace flightsim::ref {

Mat3 inertia_tensor(const InertiaEntries& e) {
  Mat3 j;
  j << e[0], e[3], e[4],  //
      e[3], e[1], e[5],   //
      e[4], e[5], e[2];
  return j;
}

Mechanism mechanism_of(const params::Params& params) {
  const auto vec = [](const params::Point3& v) { return Vec3(v[0], v[1], v[2]); };
  Mechanism mech;
  for (std::size_t i = 0; i < 6; ++i) {
    mech.platform_hinges[i] = vec(params.platform_hinges[i]);
    mech.base_hinges[i] = vec(params.base_hinges[i]);
  }
  mech.h = params.h;
  mech.gravity = params.gravity;
  if (params.platform) {
    const params::PlatformParams& body = *params.platform;
    mech.platform = MassProperties{body.mass, inertia_tensor(body.inertia), vec(body.com_offset)};
  }
  mech.center_offset = vec(params.center_offset);
  for (const params::RingParams& ring : params.rings) {
    mech.rings.push_back(
        Ring{vec(ring.axis), MassProperties{ring.mass, inertia_tensor(ring.inertia), vec(ring.com_offset)}});
  }
  return mech;
}

}  // namespace flightsim::ref
