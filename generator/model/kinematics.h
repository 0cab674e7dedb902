// flightsim::model - platform pose, legs and body frames (MODEL.md "Kinematics").
//
// Only positions and orientations are written here; every rate and acceleration is obtained with
// sym::time_derivative over the coordinates' rate map.
#pragma once

#include <array>

#include "generator/model/coordinates.h"
#include "generator/model/geometry.h"
#include "generator/model/rotation.h"

namespace flightsim::model {

/// Platform centre p = (q1, q2, h + q3) in B (m).
sym::Vector3 platform_position(const ModelParameters& p, const Coordinates& c);

/// Frames of the platform (R_P = Rx(q4) Ry(q5) Rz(q6)) and the rings (R_1 = R_P Rx(q7),
/// R_2 = R_1 Ry(q8), R_3 = R_2 Rz(q9)), with angular velocities in B.
struct BodyFrames {
  Frame platform;
  std::array<Frame, 3> rings;
};
BodyFrames body_frames(const Coordinates& c);

/// Leg geometry at a pose: arms R_P a_i, leg vectors l_i = p + R_P a_i - b_i, lengths, unit vectors.
struct Legs {
  std::array<sym::Vector3, 6> arm;
  std::array<sym::Vector3, 6> unit;
  sym::Vector<6> length;
};
Legs legs(sym::Graph& graph, const ModelParameters& p, const Coordinates& c);

/// ∂L/∂(q1..q6) (6x6).
sym::Matrix<6, 6> leg_jacobian(const Legs& legs, const Coordinates& c);

/// Turntable centre c = p + R_P d in B (m).
sym::Vector3 turntable_center(const ModelParameters& p, const Coordinates& c, const BodyFrames& frames);

}  // namespace flightsim::model
