// Motion - a prescribed motion: the 6 + n coordinates and their derivatives as a function of time.
#pragma once

#include <functional>
#include <string>

#include "runtime/reference/reference.h"

namespace flightsim {

/// The state and acceleration of the mechanism at one instant (MODEL.md: generalised coordinates).
/// q: q1..q3 in m, q4..q(6+n) in rad; qd in m/s, rad/s; qdd in m/s², rad/s². All three of length 6 + n
/// for a machine with n rings (empty when default-constructed).
struct MotionState {
  params::VecQ q, qd, qdd;
  /// At rest at the origin of every one of `coordinates` coordinates.
  static MotionState at_rest(int coordinates) {
    return {params::VecQ::Zero(coordinates), params::VecQ::Zero(coordinates), params::VecQ::Zero(coordinates)};
  }
  /// The first `coordinates` coordinates of this state (the motion of a machine with fewer rings).
  MotionState first(int coordinates) const {
    return {q.head(coordinates), qd.head(coordinates), qdd.head(coordinates)};
  }
};

/// A motion: time t (s, t >= 0) to q(t), q̇(t), q̈(t). Built-in scenarios and trajectory files are such
/// callables; the sampling loop (sampling.h) and the closed loop (closed_loop.h, as its reference) only
/// see this type.
using MotionFunction = std::function<MotionState(double t)>;

/// A motion with the facts the pipeline needs to sample it and to label its outputs.
struct Motion {
  std::string label;        ///< for report and figure titles, e.g. "paper scenario"
  double default_duration;  ///< s, > 0: used when the user gives no duration
  double max_duration;      ///< s, >= default_duration: a longer duration is an input error (+inf: none)
  MotionFunction evaluate;  ///< defined for 0 <= t <= max_duration
};

}  // namespace flightsim
