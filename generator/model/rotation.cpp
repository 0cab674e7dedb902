// flightsim::model - angular velocity by differentiation and the composition rule.
#include "generator/model/rotation.h"

#include "generator/sym/simplify.h"

namespace flightsim::model {

sym::Vector3 body_angular_velocity_of(const sym::Matrix3& rotation, const sym::RateMap& rates) {
  const sym::Matrix3 spin = rotation.transpose() * sym::time_derivative(rotation, rates);  // [ω_b]x = Rᵀ Ṙ
  return sym::simplify_trig(sym::vee(spin));
}

Frame base_frame(sym::Graph& graph) {
  return {sym::Matrix3::identity(graph), sym::Matrix3::identity(graph), sym::Vector3(graph)};
}

Frame compose(const Frame& parent, const sym::Matrix3& joint, const sym::Vector3& joint_rate) {
  return {parent.rotation * joint, joint, joint.transpose() * parent.angular_velocity_in_body + joint_rate};
}

Frame compose(const Frame& parent, const sym::Matrix3& joint, const sym::RateMap& rates) {
  return compose(parent, joint, body_angular_velocity_of(joint, rates));
}

}  // namespace flightsim::model
