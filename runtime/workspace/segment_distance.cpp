// Segment-segment distance: endpoint candidates plus the common perpendicular (cross-product form).
#include "runtime/workspace/segment_distance.h"

#include <algorithm>

namespace flightsim::workspace {
namespace {

using params::Vec3;

/// Distance from `x` to the segment [a, b].
double point_segment_distance(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double squared = d.squaredNorm();
  const double t = squared > 0.0 ? std::clamp((x - a).dot(d) / squared, 0.0, 1.0) : 0.0;
  return (a + t * d - x).norm();
}

}  // namespace

double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  // The minimum of |p(s) − q(t)| over the unit square lies on its boundary (an endpoint of one
  // segment against the other segment) unless it is the lines' common perpendicular with both feet
  // inside. Every candidate is a distance between actual points, so none can undercut the true one.
  double best = std::min({point_segment_distance(p0, q0, q1), point_segment_distance(p1, q0, q1),
                          point_segment_distance(q0, p0, p1), point_segment_distance(q1, p0, p1)});
  const Vec3 u = p1 - p0;
  const Vec3 v = q1 - q0;
  const Vec3 n = u.cross(v);
  // |u × v|² computed from the cross product itself, not as |u|²|v|² − (u·v)², which cancels to noise
  // for nearly parallel segments; exactly parallel ones (n = 0) have their minimum on the boundary.
  const double nn = n.squaredNorm();
  if (nn > 0.0) {
    const Vec3 r = q0 - p0;
    const double s = r.cross(v).dot(n) / nn;
    const double t = r.cross(u).dot(n) / nn;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) best = std::min(best, (p0 + s * u - (q0 + t * v)).norm());
  }
  return best;
}

}  // namespace flightsim::workspace
