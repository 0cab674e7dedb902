// Segment-segment distance against hand-solved cases and a long-double minimisation.
#include "runtime/workspace/segment_distance.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

namespace {

using flightsim::params::Vec3;
using flightsim::workspace::segment_distance;
using Vec3L = Eigen::Matrix<long double, 3, 1>;

// Distance from the point x(s) = p0 + s (p1 − p0) to the segment [q0, q1], in long double.
long double point_to_segment(const Vec3L& x, const Vec3L& q0, const Vec3L& q1) {
  const Vec3L d = q1 - q0;
  const long double squared = d.squaredNorm();
  const long double t = squared > 0 ? std::clamp((x - q0).dot(d) / squared, 0.0L, 1.0L) : 0.0L;
  return (q0 + t * d - x).norm();
}

// The distance of x(s) to a convex set is convex in s: golden-section search finds its minimum over
// [0, 1] to long-double precision without any closed form (an independent oracle).
double oracle(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3L a = p0.cast<long double>(), b = p1.cast<long double>();
  const Vec3L c = q0.cast<long double>(), d = q1.cast<long double>();
  const auto f = [&](long double s) { return point_to_segment(a + s * (b - a), c, d); };
  long double lo = 0, hi = 1;
  const long double ratio = (std::sqrt(5.0L) - 1) / 2;
  for (int i = 0; i < 200; ++i) {
    const long double m1 = hi - ratio * (hi - lo), m2 = lo + ratio * (hi - lo);
    (f(m1) < f(m2) ? hi : lo) = (f(m1) < f(m2) ? m2 : m1);
  }
  return static_cast<double>(std::min({f(0), f(1), f((lo + hi) / 2)}));
}

// The scale of the inputs' rounding: a few ulps of the largest coordinate involved.
double rounding(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const double scale = std::max(
      {p0.cwiseAbs().maxCoeff(), p1.cwiseAbs().maxCoeff(), q0.cwiseAbs().maxCoeff(), q1.cwiseAbs().maxCoeff()});
  return 16 * std::numeric_limits<double>::epsilon() * scale;
}

}  // namespace

TEST_CASE("Crossing segments are as far apart as their common perpendicular", "[workspace][clearance]") {
  // Two legs crossing in the x-z projection at (0, 0.5), 0.1 apart in y: the perpendicular joins midpoints.
  CHECK(segment_distance({-0.5, 0, 0}, {0.5, 0, 1}, {0.5, 0.1, 0}, {-0.5, 0.1, 1}) == Approx(0.1).epsilon(1e-14));
  // Skew lines whose common perpendicular (x = 3) misses the first segment (x in [0, 1]): the nearest
  // points are its end (1, 0, 0) and (3, 0, 1) on the second, sqrt(2² + 1²) apart.
  CHECK(segment_distance({0, 0, 0}, {1, 0, 0}, {3, -1, 1}, {3, 1, 1}) == Approx(std::sqrt(5.0)).epsilon(1e-15));
  // Touching segments (a shared point) have distance zero.
  CHECK(segment_distance({0, 0, 0}, {1, 1, 1}, {1, 1, 1}, {2, 0, 0}) == 0.0);
}

TEST_CASE("Parallel segments: overlapping ones at the lines' distance, offset ones at their ends",
          "[workspace][clearance]") {
  CHECK(segment_distance({2, 0, 0}, {2, 0, 1}, {2.3, 0, 0}, {2.3, 0, 1}) == Approx(0.3).epsilon(1e-15));
  CHECK(segment_distance({2, 0, 0}, {2, 0, 1}, {2.3, 0, 1.2}, {2.3, 0, 2.5}) ==
        Approx(std::hypot(0.3, 0.2)).epsilon(1e-15));
  // Antiparallel and collinear.
  CHECK(segment_distance({0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {0, 0, 2}) == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("A segment of zero length is a point", "[workspace][clearance]") {
  CHECK(segment_distance({0, 0, 1}, {0, 0, 1}, {-1, 0, 0}, {1, 0, 0}) == Approx(1.0).epsilon(1e-15));
  CHECK(segment_distance({0, 0, 1}, {0, 0, 1}, {3, 4, 1}, {3, 4, 1}) == Approx(5.0).epsilon(1e-15));
}

TEST_CASE("Nearly parallel segments keep full accuracy", "[workspace][clearance]") {
  // Leg-like segments 1 m long, 0.05 m apart, at angles down to 1e-12 rad: a determinant |u|²|v|² − (u·v)²
  // would be pure cancellation here.
  for (const double angle : {1e-3, 1e-6, 1e-9, 1e-12, 0.0}) {
    for (const double shift : {-0.7, 0.0, 0.4, 1.3}) {
      const Vec3 p0(0, 0, 0), p1(0, 0, 1);
      const Vec3 q0(0.05, 0.0, shift), q1(0.05 + std::sin(angle), 0.01, shift + std::cos(angle));
      INFO("angle " << angle << ", shift " << shift);
      CHECK(std::abs(segment_distance(p0, p1, q0, q1) - oracle(p0, p1, q0, q1)) <= rounding(p0, p1, q0, q1));
    }
  }
}

TEST_CASE("Random segments agree with the long-double minimisation", "[workspace][clearance]") {
  std::mt19937_64 random(14);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p0 = point(), p1 = point(), q0 = point();
    // Every fourth pair nearly parallel: q1 − q0 a tiny perturbation of p1 − p0.
    const Vec3 q1 = trial % 4 == 0 ? Vec3(q0 + (p1 - p0) + 1e-10 * point()) : point();
    INFO("trial " << trial);
    CHECK(std::abs(segment_distance(p0, p1, q0, q1) - oracle(p0, p1, q0, q1)) <= rounding(p0, p1, q0, q1));
  }
}
