// flightsim::model - orientations and angular velocities of a chain of elementary rotations.
//
// Angular velocities are derived, not typed in: for one elementary joint rotation R(θ(t)) the
// relative angular velocity comes from [ω]x = Rᵀ Ṙ (differentiation, then sin² + cos² = 1), in the
// joint's own frame. For a chain R = R_parent R_joint, Rᵀ Ṙ = R_jᵀ (R_pᵀ Ṙ_p) R_j + R_jᵀ Ṙ_j gives
// ω_b = R_jᵀ ω_parent,b + ω_joint: the recursion of body-frame rates, whose world-frame form
// R ω_b is MODEL.md's ω_P, ω_1, ω_2, ω_3.
#pragma once

#include "generator/sym/differentiate.h"
#include "generator/sym/matrix.h"

namespace flightsim::model {

/// A body's orientation in B (maps body coordinates to B), its rotation relative to the frame it was
/// composed on (for a ring, its carrier), and its angular velocity in its own coordinates (ω_b = Rᵀ ω). Newton-Euler
/// terms are cheapest in body coordinates: the inertia is constant there and each joint is one elementary turn.
struct Frame {
  sym::Matrix3 rotation;
  sym::Matrix3 joint;
  sym::Vector3 angular_velocity_in_body;
};

/// vee(Rᵀ Ṙ) for a rotation whose entries depend on the coordinates in `rates`, simplified: the
/// angular velocity in the rotated frame.
sym::Vector3 body_angular_velocity_of(const sym::Matrix3& rotation, const sym::RateMap& rates);

/// The fixed base frame (identity, at rest).
Frame base_frame(sym::Graph& graph);

/// The frame reached from `parent` through `joint` (a rotation relative to the parent) whose
/// relative angular velocity in its own coordinates is `joint_rate`.
Frame compose(const Frame& parent, const sym::Matrix3& joint, const sym::Vector3& joint_rate);

/// The same for an elementary joint, whose relative angular velocity is derived from the rotation.
Frame compose(const Frame& parent, const sym::Matrix3& joint, const sym::RateMap& rates);

}  // namespace flightsim::model
