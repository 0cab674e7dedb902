// Output - bodies, poses and hinge points of the 3-D page, from the reference.
#include "runtime/output/view_geometry.h"

#include <string>

#include "runtime/output/ring_drawing.h"
#include "runtime/reference/reference.h"

namespace flightsim {

MachineShape machine_shape(const params::Params& params) {
  const ref::Mechanism mech = ref::mechanism_of(params);
  MachineShape shape{mech, mech.base_hinges, mech.platform_hinges, {}};
  shape.bodies.push_back({BodyShape::Kind::Platform, "platform"});
  for (std::size_t k = 0; k < mech.rings.size(); ++k) {
    const params::Vec3& axis = mech.rings[k].axis;
    const std::string name = k < params.rings.size() ? params.rings[k].name : "ring " + std::to_string(k + 1);
    shape.bodies.push_back({BodyShape::Kind::Ring, name + " ring", drawn_ring_radius(k, mech.platform_hinges), axis,
                            ring_circle_across(axis)});
  }
  return shape;
}

MachineFrame machine_frame(const MachineShape& shape, const Sample& sample) {
  const ref::Mechanism& mech = shape.mechanism;
  const auto n = static_cast<Eigen::Index>(mech.coordinate_count());
  const params::VecQ q = sample.q.head(n);
  const params::VecQ rest = params::VecQ::Zero(n);  // rates do not move the bodies
  const ref::BodyMotion motion = ref::body_motion(mech, q, rest, rest);
  const params::Vec3 p(q[0], q[1], mech.h + q[2]);  // MODEL.md: p = (q1, q2, h + q3)
  const params::Mat3& platform = motion.bodies[0].rotation;
  MachineFrame frame;
  frame.bodies.push_back({Eigen::Quaterniond(platform), p});
  for (std::size_t k = 1; k < motion.bodies.size(); ++k)
    frame.bodies.push_back({Eigen::Quaterniond(motion.bodies[k].rotation), motion.center});
  for (std::size_t i = 0; i < 6; ++i) frame.platform_hinges[i] = p + platform * mech.platform_hinges[i];
  return frame;
}

}  // namespace flightsim
