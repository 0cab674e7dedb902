// Motion - user trajectories: a CSV of sampled q1..q(6+n) turned into a smooth motion.
//
// File format: a header line exactly `t,q1,...,q(6+n)` for the machine's n rings (n = 3:
// `t,q1,q2,q3,q4,q5,q6,q7,q8,q9`), then at least four rows of 7 + n
// numbers (t in s, q in m and rad as MODEL.md), t strictly increasing, every value finite. Spaces
// around a number are allowed; blank lines only at the end. Each coordinate is interpolated by a
// not-a-knot cubic spline (cubic_spline.h says why), so q̇ and q̈ are the spline's derivatives: C²,
// exact for cubic motions, errors O(h³) in q̇ and O(h²) in q̈ for smooth motions sampled every h.
// Simulation time starts at the first row: sample time τ is file time t_first + τ.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/motion/motion.h"

namespace flightsim {

/// The rows of a trajectory file as read (validated, not yet interpolated).
struct TrajectoryTable {
  std::string source;                  ///< file name, for messages and labels
  std::vector<double> t;               ///< s, strictly increasing, size >= 4
  std::vector<std::vector<double>> q;  ///< q[j][row]: coordinate j+1 at t[row], 6 + n columns
};

/// Minimum number of data rows: a not-a-knot spline needs four knots.
inline constexpr std::size_t kMinTrajectoryRows = 4;

/// Parses the CSV text of a trajectory file for a machine with `coordinates` (6 + n) coordinates.
/// `source` names it in messages.
/// Throws params::InputError naming source, the 1-based line number and the column (number and name)
/// for: a wrong header, a wrong number of fields, a field that is not a number, a non-finite value,
/// a time not greater than the previous row's, fewer than kMinTrajectoryRows rows.
TrajectoryTable parse_trajectory_csv(std::string_view text, std::string_view source, int coordinates);

/// Reads and parses the file at `path`; an unreadable file also throws params::InputError.
TrajectoryTable read_trajectory_file(const std::string& path, int coordinates);

/// The table as a Motion: label "trajectory <source>" (plus the time shift when t_first != 0), default
/// and maximum duration = t_last − t_first.
/// evaluate(τ) returns the splines and their derivatives at t_first + τ (τ clamped to the span, which
/// only absorbs the rounding of τ = k/rate at the last sample).
Motion trajectory_motion(const TrajectoryTable& table);

}  // namespace flightsim
