// Output - the machine as the 3-D page draws it: which bodies there are (static description) and where
// each is at one sample (poses and hinge points), both from the numeric reference.
//
// machine_frame() is the one place that turns a sample into drawn geometry (ref::body_motion on the
// resolved ref::Mechanism). The page itself computes no kinematics: it places what this returns. Any
// hinge layout, ring count (0..3) and ring axes come from the mechanism; the page format is a list of
// bodies.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "params/params.h"
#include "params/value_types.h"
#include "runtime/motion/sampling.h"
#include "runtime/reference/mechanism.h"

namespace flightsim {

/// What a body looks like, in its own frame.
struct BodyShape {
  enum class Kind { Platform, Ring };
  Kind kind = Kind::Platform;
  std::string name;  ///< "platform", "outer ring", ...
  /// Ring: drawn radius (m) and, in its own frame, the unit axis it turns about and the unit vector
  /// that spans its circle's plane with it (ring_drawing.h). Unused for the platform.
  double radius = 0.0;
  params::Vec3 joint_axis = params::Vec3::Zero();
  params::Vec3 across = params::Vec3::Zero();
};

/// The machine's fixed geometry: base and platform hinge points in their own frames (index i−1 for
/// leg i) and the moving bodies, platform first, then the rings (0..3) from the outside in.
struct MachineShape {
  ref::Mechanism mechanism;                     ///< what the reference computes the poses on
  std::array<params::Vec3, 6> base_hinges;      ///< b_i in B, m
  std::array<params::Vec3, 6> platform_hinges;  ///< a_i in the platform frame, m
  std::vector<BodyShape> bodies;
};

/// A body's pose in B: orientation (body frame to B) and the position of its frame's origin (m).
struct BodyPose {
  Eigen::Quaterniond rotation;
  params::Vec3 position;
};

/// Where everything is at one sample.
struct MachineFrame {
  std::vector<BodyPose> bodies;                 ///< as MachineShape::bodies
  std::array<params::Vec3, 6> platform_hinges;  ///< p + R_P a_i in B, m: the legs' upper ends
};

MachineShape machine_shape(const params::Params& params);

/// The bodies' poses and the upper leg ends at `sample` (its q; q̇, q̈ do not move anything).
MachineFrame machine_frame(const MachineShape& shape, const Sample& sample);

}  // namespace flightsim
