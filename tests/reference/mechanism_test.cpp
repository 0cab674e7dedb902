// mechanism_of: every value of a parameter set lands in the reference's Mechanism, in its own frame,
// and a kinematics-only set keeps the kinematics and refuses the dynamics naming "platform".
#include <catch2/catch.hpp>

#include "params/params.h"
#include "runtime/reference/reference.h"

namespace {

using namespace flightsim::ref;
namespace params = flightsim::params;

Vec3 vec(const params::Point3& p) { return {p[0], p[1], p[2]}; }

}  // namespace

TEST_CASE("mechanism_of carries hinge points, axes, masses and offsets over unchanged", "[reference][mechanism]") {
  params::Params p = params::default_params();
  p.base_hinges[2] = {-0.7, 0.1, 0.05};
  p.platform_hinges[4] = {0.1, -0.35, -0.02};
  p.platform->com_offset = {0.01, 0.0, -0.2};
  p.center_offset = {0.02, -0.03, 0.15};
  p.rings[1].axis = {0.6, 0.0, 0.8};
  p.rings[2].com_offset = {0.0, 0.3, 0.0};
  p.rings[2].inertia = {14, 13, 10, 0.5, 0.3, -0.4};
  const Mechanism mech = mechanism_of(p);
  REQUIRE(mech.ring_count() == 3);
  CHECK(mech.coordinate_count() == 9);
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(mech.base_hinges[i] == vec(p.base_hinges[i]));
    CHECK(mech.platform_hinges[i] == vec(p.platform_hinges[i]));
  }
  CHECK(mech.h == p.h);
  CHECK(mech.gravity == p.gravity);
  REQUIRE(mech.platform);
  CHECK(mech.platform->mass == p.platform->mass);
  CHECK(mech.platform->com_offset == vec(p.platform->com_offset));
  CHECK(mech.platform->inertia == inertia_tensor(p.platform->inertia));
  CHECK(mech.center_offset == vec(p.center_offset));
  for (std::size_t k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(mech.rings[k].axis == vec(p.rings[k].axis));
    CHECK(mech.rings[k].body.mass == p.rings[k].mass);
    CHECK(mech.rings[k].body.inertia == inertia_tensor(p.rings[k].inertia));
    CHECK(mech.rings[k].body.com_offset == vec(p.rings[k].com_offset));
  }
  // URDF-style entries: the tensor's own off-diagonal entries, symmetric.
  Mat3 expected;
  expected << 14, 0.5, 0.3,  //
      0.5, 13, -0.4,         //
      0.3, -0.4, 10;
  CHECK(mech.rings[2].body.inertia == expected);
}

TEST_CASE("The default parameters are three rings about x, y, z with every mass centre on its joint",
          "[reference][mechanism]") {
  const Mechanism mech = mechanism_of(params::default_params());
  REQUIRE(mech.ring_count() == 3);
  CHECK(mech.rings[0].axis == Vec3::UnitX());
  CHECK(mech.rings[1].axis == Vec3::UnitY());
  CHECK(mech.rings[2].axis == Vec3::UnitZ());
  CHECK(mech.platform->com_offset == Vec3::Zero());
  for (const Ring& ring : mech.rings) CHECK(ring.body.com_offset == Vec3::Zero());
}

TEST_CASE("A kinematics-only parameter set serves the kinematics and refuses the dynamics naming \"platform\"",
          "[reference][mechanism]") {
  params::Params p = params::default_params();
  p.platform.reset();
  const Mechanism mech = mechanism_of(p);
  CHECK_FALSE(mech.platform);
  CHECK(leg_lengths(mech, Vec6::Zero()) == leg_lengths(mechanism_of(params::default_params()), Vec6::Zero()));
  const VecQ rest = VecQ::Zero(9);
  CHECK_THROWS_AS(inverse_dynamics(mech, rest, rest, rest), params::InputError);
  CHECK_THROWS_WITH(mass_matrix(mech, rest), Catch::Contains("\"platform\""));
  CHECK_THROWS_WITH(energy(mech, rest, rest), Catch::Contains("\"platform\""));
}
