// The mechanism the numeric reference computes on (MODEL.md "General mechanisms"): any six base and
// platform hinge points, 0..3 rings each turning about its own axis, mass centres off the joints.
// mechanism_of is the one place that reads the parameter file's layout.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "params/params.h"
#include "params/value_types.h"

namespace flightsim::ref {

using params::InertiaEntries;
using params::Mat3;
using params::Vec3;

/// The 3×3 tensor [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] (kg·m²) of URDF-style entries.
Mat3 inertia_tensor(const InertiaEntries& entries);

/// Mass properties of one rigid body, in the body's own frame.
struct MassProperties {
  double mass = 0;                 ///< kg
  Mat3 inertia = Mat3::Zero();     ///< kg·m², about the mass centre
  Vec3 com_offset = Vec3::Zero();  ///< m: mass centre relative to the body's joint point (A or C)
};

/// One ring of the turntable.
struct Ring {
  Vec3 axis = Vec3::UnitX();  ///< unit u_k, fixed in the carrier's frame (the platform or the next outer ring)
  MassProperties body;
};

/// Everything the reference needs, resolved to vectors and tensors (index i−1 for leg i).
struct Mechanism {
  std::array<Vec3, 6> base_hinges;         ///< b_i in B (m)
  std::array<Vec3, 6> platform_hinges;     ///< a_i in the platform frame, origin A (m)
  double h = 0;                            ///< home height of A (m): p = (q1, q2, h + q3)
  double gravity = 0;                      ///< g0 (m/s²): gravity is (0, 0, −g0) in B
  std::optional<MassProperties> platform;  ///< absent in a kinematics-only file
  Vec3 center_offset = Vec3::Zero();       ///< d (m, platform frame): turntable centre c = p + R_P d
  std::vector<Ring> rings;                 ///< outermost first, 0..3

  int ring_count() const { return static_cast<int>(rings.size()); }
  /// 6 + n: the length of q, q̇ and q̈.
  int coordinate_count() const { return 6 + ring_count(); }
};

/// The mechanism a valid parameter set describes.
Mechanism mechanism_of(const params::Params& params);

}  // namespace flightsim::ref
