// Tests - the constant-orientation workspace of a machine with only leg limits, whose volume is an
// integral we can evaluate independently, and the box widening.
//
// At attitude 0 with every hinge at z = 0, leg i's vector is p - c_i with c_i = b_i - a_i - (0, 0, h)
// and p = (q1, q2, q3): leg_min <= |p - c_i| <= leg_max is a spherical shell about c_i, all c_i at
// height t = q3 + h = 0. Above that plane (t > 0) the column over (x, y) allowed by leg i is
// t in [sqrt(max(0, leg_min^2 - d_i^2)), sqrt(leg_max^2 - d_i^2)], d_i the horizontal distance to c_i;
// the six intervals intersect in one interval, so the volume above the plane is
// V = integral over (x, y) of max(0, min_i hi_i - max_i lo_i). The mirror image below the plane is a
// second piece that the workspace around home must not count; the plane itself holds no allowed point
// (checked below), so the pieces are disconnected.
#include "runtime/workspace/region.h"

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "params/params.h"

namespace flightsim::workspace {
namespace {

struct Shells {
  std::array<Eigen::Vector2d, 6> centres;  // c_i in (x, y)
  double leg_min, leg_max;

  // Allowed t = q3 + h above the plane over (x, y): [lo, hi], empty when hi < lo.
  std::pair<double, double> column(double x, double y) const {
    double lo = 0, hi = leg_max;
    for (const Eigen::Vector2d& c : centres) {
      const double d2 = (Eigen::Vector2d(x, y) - c).squaredNorm();
      if (d2 > leg_max * leg_max) return {1, 0};
      lo = std::max(lo, std::sqrt(std::max(0.0, leg_min * leg_min - d2)));
      hi = std::min(hi, std::sqrt(leg_max * leg_max - d2));
    }
    return {lo, hi};
  }
};

Shells shells_of(const params::Params& p) {
  Shells s{{}, p.limits->leg_min, p.limits->leg_max};
  for (int i = 0; i < 6; ++i) {
    REQUIRE(p.base_hinges[i][2] == 0.0);
    REQUIRE(p.platform_hinges[i][2] == 0.0);
    s.centres[i] = {p.base_hinges[i][0] - p.platform_hinges[i][0], p.base_hinges[i][1] - p.platform_hinges[i][1]};
  }
  return s;
}

// Midpoint rule on an n x n grid over [-r, r]^2: its error, O(step^1.5) at the sqrt edges of the
// integrand, is below 1e-4 m^3 for n = 1200 here, far below the scans' error bounds.
double shell_volume(const Shells& s, double r, int n) {
  const double step = 2 * r / n;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto [lo, hi] = s.column(-r + (i + 0.5) * step, -r + (j + 0.5) * step);
      sum += std::max(0.0, hi - lo);
    }
  return sum * step * step;
}

params::Params leg_limits_only() {
  params::Params p = params::default_params();
  p.limits = params::LegLimits(0.9, 1.4);
  return p;
}

RegionRequest translation_request(const params::Params& p, int resolution) {
  const double reach = 4 * p.limits->leg_max;
  return {params::Vec6::Zero(), {0, 1, 2}, {0.05, 0.05, 0.05}, {reach, reach, reach}, resolution};
}

TEST_CASE("the plane of the shells' centres holds no pose inside the leg limits", "[workspace][region]") {
  const Shells s = shells_of(leg_limits_only());
  const double r = s.leg_max + 1.0;
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j <= 400; ++j) {
      const Eigen::Vector2d xy(-r + i * 2 * r / 400, -r + j * 2 * r / 400);
      const bool allowed = std::all_of(s.centres.begin(), s.centres.end(), [&](const Eigen::Vector2d& c) {
        const double d = (xy - c).norm();
        return d >= s.leg_min && d <= s.leg_max;
      });
      REQUIRE_FALSE(allowed);
    }
}

TEST_CASE("the leg-limit workspace's volume matches the integral within its error bound", "[workspace][region]") {
  const params::Params p = leg_limits_only();
  const double exact = shell_volume(shells_of(p), p.limits->leg_max + 1.0, 1200);
  const PoseEvaluator evaluator(p);
  const RegionScan coarse = scan_region(evaluator, translation_request(p, 31), {});
  const RegionScan fine = scan_region(evaluator, translation_request(p, 51), {});
  INFO("exact " << exact << " m^3, coarse " << coarse.volume << " +- " << coarse.volume_error << ", fine "
                << fine.volume << " +- " << fine.volume_error);
  CHECK_FALSE(coarse.capped);
  CHECK(std::abs(coarse.volume - exact) <= coarse.volume_error);
  CHECK(std::abs(fine.volume - exact) <= fine.volume_error);
  CHECK(fine.volume_error < 0.75 * coarse.volume_error);  // ~ step: 30/50 of it
  // The box was widened from 5 cm to hold the whole piece above the plane, and none of the mirror piece.
  CHECK(fine.grid.min[2] > -p.h);
  CHECK(fine.grid.max[0] - fine.grid.min[0] > 0.5);
}

TEST_CASE("a box capped below the region's size reports it", "[workspace][region]") {
  const params::Params p = leg_limits_only();
  RegionRequest request = translation_request(p, 11);
  request.cap = {0.05, 0.05, 0.05};
  const RegionScan scan = scan_region(PoseEvaluator(p), request, {});
  CHECK(scan.capped);
  CHECK(scan.grid.max[0] == 0.05);
  CHECK(scan.points_inside == scan.grid.size());
}

}  // namespace
}  // namespace flightsim::workspace
