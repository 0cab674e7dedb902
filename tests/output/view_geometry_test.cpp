// Tests - the bodies and poses the 3-D page places (runtime/output/view_geometry.h) against the reference.
#include "runtime/output/view_geometry.h"

#include <catch2/catch.hpp>

#include "params/params.h"
#include "runtime/output/ring_drawing.h"
#include "runtime/reference/reference.h"

namespace flightsim {
namespace {

// Quaternion from a rotation matrix and back: a few roundings of unit-sized numbers.
constexpr double kRotationTolerance = 1e-14;

}  // namespace

TEST_CASE("The page's bodies are the platform, then the rings from the outside in", "[view]") {
  const params::Params params = params::default_params();
  const MachineShape shape = machine_shape(params);
  REQUIRE(shape.bodies.size() == 4);
  CHECK(shape.bodies[0].kind == BodyShape::Kind::Platform);
  const ref::Mechanism mech = ref::mechanism_of(params);
  CHECK(shape.base_hinges == mech.base_hinges);
  CHECK(shape.platform_hinges == mech.platform_hinges);
  double circumradius = 0.0;
  for (const auto& a : mech.platform_hinges) circumradius = std::max(circumradius, a.norm());
  for (std::size_t k = 0; k < 3; ++k) {
    const BodyShape& ring = shape.bodies[k + 1];
    CHECK(ring.kind == BodyShape::Kind::Ring);
    CHECK(ring.name == params.rings[k].name + " ring");
    CHECK(ring.radius == kRingRadiusFactor[k] * circumradius);
    CHECK(ring.joint_axis == params::Vec3::Unit(static_cast<Eigen::Index>(k)));  // x, y, z: the default joints
    // The default circles: outer in its X-Y plane, middle in Y-Z, inner in Z-X.
    CHECK(ring.across == params::Vec3::Unit(static_cast<Eigen::Index>((k + 1) % 3)));
  }
  CHECK(shape.bodies[1].radius > shape.bodies[2].radius);
  CHECK(shape.bodies[2].radius > shape.bodies[3].radius);
}

TEST_CASE("A mechanism with fewer rings has as many ring bodies per frame", "[view]") {
  MachineShape shape = machine_shape(params::default_params());
  for (const std::size_t rings : {0u, 1u}) {
    shape.mechanism.rings.resize(rings);
    shape.bodies.resize(1 + rings);
    Sample sample;
    sample.q.resize(9);
    sample.q << 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.7, 0.0, 0.0;  // q8, q9 belong to no ring here
    const MachineFrame frame = machine_frame(shape, sample);
    CHECK(frame.bodies.size() == 1 + rings);
    if (rings == 1)
      CHECK((frame.bodies[1].rotation.toRotationMatrix() - ref::platform_rotation(sample.q.head<6>()) * ref::rot_x(0.7))
                .norm() <= kRotationTolerance);
  }
}

TEST_CASE("A ring's circle spans its joint axis and a unit vector across it, whatever the axis", "[view]") {
  for (const params::Vec3& axis :
       {params::Vec3(1, 2, 2).normalized(), params::Vec3(0, -1, 0), params::Vec3(0.6, 0, -0.8)}) {
    const params::Vec3 across = ring_circle_across(axis);
    INFO(axis.transpose());
    CHECK(std::abs(across.norm() - 1.0) <= 1e-15);
    CHECK(std::abs(across.dot(axis)) <= 1e-15);
  }
}

TEST_CASE("Each body sits where the reference puts it: platform at p, rings at C, turned by R_k", "[view]") {
  params::Params params = params::default_params();
  params.center_offset = {0.02, -0.03, 0.25};  // C away from the platform centre
  const MachineShape shape = machine_shape(params);
  Sample sample;
  sample.q.resize(9);
  sample.q << 0.03, -0.02, 0.04, 0.1, -0.05, 0.3, 0.7, -0.4, 2.5;
  sample.qd.setConstant(9, 5.0);  // rates must not move anything
  sample.qdd.setConstant(9, -7.0);
  const MachineFrame frame = machine_frame(shape, sample);
  const ref::BodyMotion motion = ref::body_motion(ref::mechanism_of(params), sample.q, sample.qd, sample.qdd);
  const params::Vec3 p(sample.q[0], sample.q[1], params.h + sample.q[2]);
  REQUIRE(frame.bodies.size() == 4);
  CHECK(frame.bodies[0].position == p);
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("body " << k);
    CHECK((frame.bodies[k].rotation.toRotationMatrix() - motion.bodies[k].rotation).norm() <= kRotationTolerance);
    if (k > 0) CHECK((frame.bodies[k].position - motion.center).norm() <= kRotationTolerance);
  }
  CHECK((motion.center - (p + motion.bodies[0].rotation * params::Vec3(0.02, -0.03, 0.25))).norm() <=
        kRotationTolerance);
  for (std::size_t i = 0; i < 6; ++i)
    CHECK(frame.platform_hinges[i] == p + motion.bodies[0].rotation * shape.platform_hinges[i]);
}

}  // namespace flightsim
