// flightsim::model - platform pose, legs and body frames (MODEL.md "Kinematics", "General mechanisms").
//
// Only positions and orientations are written here; every rate and acceleration is obtained with
// sym::time_derivative over the coordinates' rate map.
#pragma once

#include <array>
#include <vector>

#include "generator/model/coordinates.h"
#include "generator/model/geometry.h"
#include "generator/model/rotation.h"

namespace flightsim::model {

/// Platform centre p = (q1, q2, h + q3) in B (m).
sym::Vector3 platform_position(const ModelParameters& p, const Coordinates& c);

/// Frames of the platform (R_P = Rx(q4) Ry(q5) Rz(q6)) and of the rings, outermost first
/// (R_k = R_{k-1} Rot(u_k, q_{6+k}), R_0 = R_P), with angular velocities in body coordinates.
struct BodyFrames {
  Frame platform;
  std::vector<Frame> rings;
};
BodyFrames body_frames(const ModelParameters& p, const Coordinates& c);

/// Ring k's joint axis in B, R_{k-1} u_k (unit).
sym::Vector3 ring_axis_in_base(const ModelParameters& p, const BodyFrames& frames, std::size_t k);

/// Leg geometry at a pose: arms R_P a_i, leg vectors l_i = p + R_P a_i - b_i, lengths, unit vectors.
struct Legs {
  std::array<sym::Vector3, 6> arm;
  std::array<sym::Vector3, 6> leg_vector;  ///< l_i
  std::array<sym::Vector3, 6> unit;
  sym::Vector<6> length;
};
Legs legs(sym::Graph& graph, const ModelParameters& p, const Coordinates& c);

/// ∂L/∂(q1..q6) (6x6).
sym::Matrix<6, 6> leg_jacobian(const Legs& legs, const Coordinates& c);

/// Leg rates L̇ and accelerations L̈, the time derivatives of the lengths.
struct LegRates {
  sym::Vector<6> rate, acceleration;
};
LegRates leg_rates(const Legs& legs, const Coordinates& c);

/// det W, W = [R_P u_1, R_1 u_2, R_2 u_3] (three rings): the gimbal singularity measure, 0 where the
/// ring-rate map loses rank.
sym::Expr gimbal_determinant(const ModelParameters& p, const Coordinates& c);

/// Turntable centre c = p + R_P d in B (m).
sym::Vector3 turntable_center(const ModelParameters& p, const Coordinates& c, const BodyFrames& frames);

}  // namespace flightsim::model
