// flightsim::model - orientations and angular velocities of a chain of elementary rotations.
//
// Angular velocities are derived, not typed in: for one elementary joint rotation R(θ(t)) the
// relative angular velocity comes from [ω]x = Ṙ Rᵀ (differentiation, then sin² + cos² = 1). For a
// chain R = R_parent R_joint, Ṙ Rᵀ = Ṙ_p R_pᵀ + R_p (Ṙ_j R_jᵀ) R_pᵀ gives ω = ω_parent + R_parent ω_joint,
// which is how MODEL.md's ω_P, ω_1, ω_2, ω_3 arise.
#pragma once

#include "generator/sym/differentiate.h"
#include "generator/sym/matrix.h"

namespace flightsim::model {

/// A body's orientation in B (maps body coordinates to B) and its angular velocity in B.
struct Frame {
  sym::Matrix3 rotation;
  sym::Vector3 angular_velocity;
};

/// vee(Ṙ Rᵀ) for a rotation whose entries depend on the coordinates in `rates`, simplified.
sym::Vector3 angular_velocity_of(const sym::Matrix3& rotation, const sym::RateMap& rates);

/// The fixed base frame (identity, at rest).
Frame base_frame(sym::Graph& graph);

/// The frame reached from `parent` through `joint` (an elementary rotation, relative to the parent).
Frame compose(const Frame& parent, const sym::Matrix3& joint, const sym::RateMap& rates);

}  // namespace flightsim::model
