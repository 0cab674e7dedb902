// flightsim::model - angular velocity by differentiation and the composition rule.
#include "generator/model/rotation.h"

#include "generator/sym/simplify.h"

namespace flightsim::model {

sym::Vector3 angular_velocity_of(const sym::Matrix3& rotation, const sym::RateMap& rates) {
  const sym::Matrix3 spin = sym::time_derivative(rotation, rates) * rotation.transpose();  // [ω]x = Ṙ Rᵀ
  return sym::simplify_trig(sym::vee(spin));
}

Frame base_frame(sym::Graph& graph) { return {sym::Matrix3::identity(graph), sym::Vector3(graph)}; }

Frame compose(const Frame& parent, const sym::Matrix3& joint, const sym::RateMap& rates) {
  return {parent.rotation * joint, parent.angular_velocity + parent.rotation * angular_velocity_of(joint, rates)};
}

}  // namespace flightsim::model
