// Fixtures of the general-mechanism reference tests: seeded random mechanisms of MODEL.md's "General
// mechanisms" family (3-D hinge points in 6-6, 3-3, 6-3 and 3-6 layouts, 0..3 rings about random unit
// axes, random mass-centre offsets and inertias) and states and trajectories of 6 + n coordinates.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "runtime/reference/reference.h"

namespace flightsim::ref::testing {

/// Which hinge points coincide: "6-6" none; "3-3" base pairs (1,2), (3,4), (5,6) and platform pairs
/// (2,3), (4,5), (6,1) (the octahedral layout); "6-3" only the platform pairs; "3-6" only the base
/// pairs (LinuxCNC's default genhexkins machine).
enum class HingeLayout { SixSix, ThreeThree, SixThree, ThreeSix };

inline std::string layout_name(HingeLayout layout) {
  switch (layout) {
    case HingeLayout::SixSix: return "6-6";
    case HingeLayout::ThreeThree: return "3-3";
    case HingeLayout::SixThree: return "6-3";
    case HingeLayout::ThreeSix: return "3-6";
  }
  return "?";
}

/// q, q̇, q̈ of 6 + n coordinates at one instant.
struct GeneralState {
  VecQ q, qd, qdd;
};

/// Σ amplitude sin(rate t + phase) per coordinate, with exact derivatives: the first 6 + n coordinates
/// of a motion in which every coordinate moves (ring angles up to 3 rad, rates up to ~6 rad/s).
inline GeneralState general_trajectory(int ring_count, double t) {
  const double amplitude[9] = {0.07, 0.05, 0.06, 0.2, 0.15, 0.25, 2.0, 1.2, 3.0};
  const double rate[9] = {0.9, 1.3, 0.7, 1.1, 1.7, 1.4, 0.8, 1.9, 1.5};
  const double phase[9] = {0.1, 0.7, 1.3, 0.4, 2.1, 0.9, 0.3, 1.7, 2.5};
  const int size = 6 + ring_count;
  GeneralState s{VecQ(size), VecQ(size), VecQ(size)};
  for (int j = 0; j < size; ++j) {
    const double angle = rate[j] * t + phase[j];
    s.q[j] = amplitude[j] * std::sin(angle);
    s.qd[j] = amplitude[j] * rate[j] * std::cos(angle);
    s.qdd[j] = -amplitude[j] * rate[j] * rate[j] * std::sin(angle);
  }
  return s;
}

/// Seeded random mechanisms and states. The hinge circles (base radius 0.6–0.8 m, platform 0.3–0.5 m,
/// heights ±0.08 m, home height 0.9–1.2 m) keep every mechanism about as large as the paper's, so the
/// tolerances derived for a ~1 m machine apply; a layout whose leg Jacobian at home has a condition
/// number above kMaxHomeCondition is drawn again (the parameter file rejects singular ones).
class RandomMechanisms {
 public:
  static constexpr double kMaxHomeCondition = 100;

  explicit RandomMechanisms(unsigned seed) : engine_(seed) {}

  Mechanism mechanism(HingeLayout layout, int ring_count) {
    for (;;) {
      Mechanism mech;
      mech.h = uniform(0.9, 1.2);
      mech.gravity = 9.80665;
      place_hinges(mech, layout);
      mech.center_offset = random_vector(0.1);
      mech.platform = body(50, 100, 0.1);
      for (int k = 0; k < ring_count; ++k) mech.rings.push_back(Ring{unit_vector(), body(20, 100, 0.1)});
      if (home_condition(mech) <= kMaxHomeCondition) return mech;
    }
  }

  /// |q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..6| <= 0.25 rad, ring angles any; rates, accelerations ~ N(0, 1).
  GeneralState state(const Mechanism& mech) {
    const int size = mech.coordinate_count();
    GeneralState s{VecQ(size), VecQ(size), VecQ(size)};
    const double bound[6] = {0.1, 0.1, 0.08, 0.25, 0.25, 0.25};
    for (int j = 0; j < size; ++j) {
      s.q[j] = j < 6 ? uniform(-bound[j], bound[j]) : uniform(-std::numbers::pi, std::numbers::pi);
      s.qd[j] = normal_(engine_);
      s.qdd[j] = normal_(engine_);
    }
    return s;
  }

  double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(engine_); }

  Vec3 unit_vector() {
    const Vec3 v(normal_(engine_), normal_(engine_), normal_(engine_));
    return v.norm() > 1e-3 ? v.normalized() : unit_vector();
  }

 private:
  static double home_condition(const Mechanism& mech) {
    const Eigen::JacobiSVD<Mat6> svd(leg_jacobian(mech, Vec6::Zero()));
    return svd.singularValues()[0] / svd.singularValues()[5];
  }

  Vec3 random_vector(double bound) { return {uniform(-bound, bound), uniform(-bound, bound), uniform(-bound, bound)}; }

  /// Six points near the angles 60°·i + offset on a circle of the given radius range, heights ±0.08 m;
  /// pairs (i, i+1) starting at `first_of_pair` made coincident when `paired`.
  std::array<Vec3, 6> hinge_circle(double radius_low, double radius_high, double offset, bool paired,
                                   std::size_t first_of_pair) {
    std::array<Vec3, 6> points;
    for (std::size_t i = 0; i < 6; ++i) {
      const double angle = std::numbers::pi / 3 * static_cast<double>(i) + offset + uniform(-0.25, 0.25);
      const double radius = uniform(radius_low, radius_high);
      points[i] = Vec3(radius * std::cos(angle), radius * std::sin(angle), uniform(-0.08, 0.08));
    }
    if (paired) {
      for (std::size_t i = first_of_pair; i < first_of_pair + 6; i += 2) points[(i + 1) % 6] = points[i % 6];
    }
    return points;
  }

  void place_hinges(Mechanism& mech, HingeLayout layout) {
    const bool base_paired = layout == HingeLayout::ThreeThree || layout == HingeLayout::ThreeSix;
    const bool platform_paired = layout == HingeLayout::ThreeThree || layout == HingeLayout::SixThree;
    mech.base_hinges = hinge_circle(0.6, 0.8, 0.0, base_paired, 0);
    // The platform circle turned by 30°, so leg i leans between its base point and the next one.
    mech.platform_hinges = hinge_circle(0.3, 0.5, std::numbers::pi / 6, platform_paired, 5);
  }

  /// A body with mass in [mass_low, mass_high] kg, principal moments 2–15 kg·m² obeying the triangle
  /// inequality, principal axes turned at random and its mass centre within ±offset m of the joint.
  MassProperties body(double mass_low, double mass_high, double offset) {
    const double i1 = uniform(2, 15), i2 = uniform(2, 15);
    const double i3 = uniform(std::abs(i1 - i2) + 0.5, i1 + i2 - 0.5);
    const Eigen::Quaterniond turn(normal_(engine_), normal_(engine_), normal_(engine_), normal_(engine_));
    const Mat3 axes = turn.normalized().toRotationMatrix();
    return {uniform(mass_low, mass_high), axes * Vec3(i1, i2, i3).asDiagonal() * axes.transpose(),
            random_vector(offset)};
  }

  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace flightsim::ref::testing
