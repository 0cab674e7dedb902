// Reference assembly-mode tests: the leg-line determinant, base-plane clearance and facing margins
// that tell the machine's own forward-kinematics solution from the other ones (see reference.h).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/reference/reference.h"
#include "runtime/reference/reference_detail.h"

namespace flightsim::ref {
namespace {

/// x + 2πk in (−π, π].
double wrap_angle(double angle) {
  const double wrapped = std::remainder(angle, 2 * std::numbers::pi);
  return wrapped == -std::numbers::pi ? std::numbers::pi : wrapped;
}

/// Three significant digits: enough to tell a margin of -1 (mirrored) from one of -0.001 (just across).
std::string margin_text(double margin) {
  std::ostringstream text;
  text.precision(3);
  text << margin;
  return text.str();
}

}  // namespace

Mat6 leg_line_matrix(const Mechanism& mech, const Vec6& pose) {
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  Mat6 lines;
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3 s = legs.leg[k].normalized();
    lines.block<1, 3>(i, 0) = s.transpose();
    lines.block<1, 3>(i, 3) = legs.lever[k].cross(s).transpose();
  }
  return lines;
}

double AssemblyModeMargins::min() const { return std::min({leg_lines, base_clearance, facing}); }

AssemblyModeMargins assembly_mode_margins(const Mechanism& mech, const Vec6& pose) {
  const Vec6 home = Vec6::Zero();
  const detail::LegVectors legs = detail::leg_vectors(mech, pose);
  const detail::LegVectors home_legs = detail::leg_vectors(mech, home);
  AssemblyModeMargins margins;
  margins.leg_lines = leg_line_matrix(mech, pose).determinant() / leg_line_matrix(mech, home).determinant();
  margins.base_clearance = legs.leg[0].z() / home_legs.leg[0].z();
  for (std::size_t i = 1; i < 6; ++i) {
    margins.base_clearance = std::min(margins.base_clearance, legs.leg[i].z() / home_legs.leg[i].z());
  }
  margins.facing = platform_rotation(pose)(2, 2);
  return margins;
}

std::string assembly_mode_violations(const AssemblyModeMargins& margins) {
  std::vector<std::string> failed;
  if (!(margins.leg_lines > 0)) {
    failed.push_back("leg-line determinant of the other sign than at home (margin " + margin_text(margins.leg_lines) +
                     ")");
  }
  if (!(margins.base_clearance > 0)) {
    failed.push_back("a platform hinge below the base plane (clearance margin " + margin_text(margins.base_clearance) +
                     ")");
  }
  if (!(margins.facing > 0)) {
    failed.push_back("platform turned over (facing margin " + margin_text(margins.facing) + ")");
  }
  std::string joined;
  for (const std::string& text : failed) joined += (joined.empty() ? "" : "; ") + text;
  return joined;
}

Vec6 canonical_pose(const Vec6& pose) {
  Vec6 out = pose;
  if (std::abs(wrap_angle(pose[4])) > std::numbers::pi / 2) {
    // Rx(a + π) Ry(π − b) Rz(c + π) = Rx(a) Ry(b) Rz(c): the same platform orientation.
    out[3] = pose[3] + std::numbers::pi;
    out[4] = std::numbers::pi - pose[4];
    out[5] = pose[5] + std::numbers::pi;
  }
  for (int i = 3; i < 6; ++i) out[i] = wrap_angle(out[i]);
  return out;
}

}  // namespace flightsim::ref
