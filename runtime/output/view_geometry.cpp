// Output - bodies, poses and hinge points of the 3-D page, from the reference.
#include "runtime/output/view_geometry.h"

#include "runtime/output/ring_drawing.h"
#include "runtime/reference/reference.h"

namespace flightsim {

MachineShape machine_shape(const params::Params& params) {
  const ref::Mechanism mech = ref::mechanism_of(params);
  MachineShape shape{mech.base_hinges, mech.platform_hinges, {}};
  shape.bodies.push_back({BodyShape::Kind::Platform, "platform"});
  for (std::size_t k = 0; k < params.rings.size(); ++k) {
    shape.bodies.push_back({BodyShape::Kind::Ring, params.rings[k].name + " ring",
                            drawn_ring_radius(k, mech.platform_hinges), kRingPlaneAxes[k], kRingJointAxis[k]});
  }
  return shape;
}

MachineFrame machine_frame(const params::Params& params, const MachineShape& shape, const Sample& sample) {
  const params::Vec9 rest = params::Vec9::Zero();  // rates do not move the bodies
  const ref::BodyMotion motion = ref::body_motion(ref::mechanism_of(params), sample.q, rest, rest);
  const params::Vec3 p(sample.q[0], sample.q[1], params.h + sample.q[2]);  // MODEL.md: p = (q1, q2, h + q3)
  MachineFrame frame;
  frame.bodies.push_back({Eigen::Quaterniond(motion.bodies[0].rotation), p});
  for (std::size_t k = 1; k < shape.bodies.size(); ++k)
    frame.bodies.push_back({Eigen::Quaterniond(motion.bodies[k].rotation), motion.center});
  for (std::size_t i = 0; i < 6; ++i) frame.platform_hinges[i] = p + motion.bodies[0].rotation * shape.platform_hinges[i];
  return frame;
}

}  // namespace flightsim
