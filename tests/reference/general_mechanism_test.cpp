// Reference on random general mechanisms (MODEL.md "General mechanisms"): 3-D hinge points with
// coincident pairs, 0..3 rings about random non-orthogonal axes, mass centres off the joints. Hand
// derivatives against central differences, power balance, FD ∘ ID, the mass matrix, Lagrange's
// equations, forward kinematics, closed-form gravity moments and the gimbal determinant.
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "reference/random_mechanism.h"
#include "reference/reference_checks.h"
#include "reference/reference_fixtures.h"
#include "runtime/reference/reference.h"

namespace {

using namespace flightsim::ref;
namespace params = flightsim::params;
using flightsim::ref::testing::central_difference;
using flightsim::ref::testing::check_close;
using flightsim::ref::testing::GeneralState;
using flightsim::ref::testing::HingeLayout;
using flightsim::ref::testing::kJacobianTolerance;
using flightsim::ref::testing::kPoseStep;
using flightsim::ref::testing::kTimeDerivativeTolerance;
using flightsim::ref::testing::kTimeStep;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// The mechanisms are drawn as large as the paper's (~1 m, masses 20–100 kg, inertias 2–15 kg·m²), so the
// step sizes and the truncation/rounding bounds of reference_test.cpp and reference_dynamics_test.cpp
// carry over (reference_checks.h for ∂L/∂q and d/dt); the others are restated here.
// dE/dt, step 2e-5 s: |E| ≲ 6e3 J (weight ≲ 5e3 N at ≲ 1.3 m) gives rounding eps·6e3/2e-5 ≈ 7e-8 W;
// kinetic energy ≲ 5e2 J turning at ≲ 6 rad/s has |E'''| ≲ 5e2·6³ ≈ 1e5 W/s², truncation 4e-10·1e5/6
// ≈ 7e-6 W. Actuator powers are O(10–1e3 W).
constexpr double kEnergyStep = 2e-5;
constexpr double kPowerTolerance = 2e-5;
// ∂V/∂q, step 1e-5: V ≲ 6e3 J, rounding eps·6e3/1e-5 ≈ 1.3e-7 N, truncation 1e-10/6·|V'''| negligible.
constexpr double kGravityTolerance = 2e-6;
// Ṁ q̇ − ∂T/∂q by central differences, step 1e-5: M entries ≲ 5e2, |q̇| ≲ 4: truncation and rounding
// ≲ 1e-10/6·5e2·16 + eps·5e2·16/1e-5 ≈ 2e-7 (N or N·m).
constexpr double kLagrangeTolerance = 2e-6;
// FK: residual 1e-12 m maps to ≲ κ(∂L/∂q)·1e-12 in the pose; κ ≲ 1e2 near home.
constexpr double kFkPoseTolerance = 1e-9;

constexpr HingeLayout kLayouts[] = {HingeLayout::SixSix, HingeLayout::ThreeThree, HingeLayout::SixThree,
                                    HingeLayout::ThreeSix};

/// One mechanism of every layout for every ring count n = 0..3, drawn from `seed`.
struct Case {
  std::string name;
  Mechanism mech;
};
std::vector<Case> random_cases(unsigned seed) {
  testing::RandomMechanisms random(seed);
  std::vector<Case> cases;
  for (const HingeLayout layout : kLayouts) {
    for (int n = 0; n <= 3; ++n) {
      cases.push_back(
          {testing::layout_name(layout) + ", " + std::to_string(n) + " rings", random.mechanism(layout, n)});
    }
  }
  return cases;
}

double condition_number(const MatQ& m) {
  const Eigen::JacobiSVD<MatQ> svd(m);
  return svd.singularValues()[0] / svd.singularValues()[svd.singularValues().size() - 1];
}

/// Σ F_i L̇_i + Σ M_k q̇_{6+k} (W).
double actuator_power(const Mechanism& mech, const GeneralState& s) {
  const Efforts efforts = inverse_dynamics(mech, s.q, s.qd, s.qdd);
  double power = efforts.F.dot(leg_rates(mech, s.q.head<6>(), s.qd.head<6>()));
  // An explicit sum: GCC 12 misreads Eigen's vectorised dot of the bounded M (-Warray-bounds).
  for (int k = 0; k < mech.ring_count(); ++k) power += efforts.M[k] * s.qd[6 + k];
  return power;
}

}  // namespace

TEST_CASE("General mechanisms: the leg Jacobian matches central differences", "[reference][general]") {
  testing::RandomMechanisms states(31);
  for (const auto& [name, mech] : random_cases(31)) {
    for (int sample = 0; sample < 10; ++sample) {
      const Vec6 pose = states.state(mech).q.head<6>();
      CAPTURE(name, sample, pose.transpose());
      Mat6 numeric;
      for (int j = 0; j < 6; ++j) {
        const auto lengths_along_j = [&](double x) {
          Vec6 moved = pose;
          moved[j] = x;
          return leg_lengths(mech, moved);
        };
        numeric.col(j) = central_difference(lengths_along_j, pose[j], kPoseStep);
      }
      check_close("∂L/∂q", leg_jacobian(mech, pose), numeric, kJacobianTolerance);
    }
  }
}

TEST_CASE("General mechanisms: leg rates, accelerations and every body's motion match central differences",
          "[reference][general]") {
  for (const auto& [name, mech] : random_cases(32)) {
    const int n = mech.ring_count();
    const auto motion_at = [&, n = n](double time) {
      const GeneralState s = testing::general_trajectory(n, time);
      return body_motion(mech, s.q, s.qd, s.qdd);
    };
    for (double t = 0.0; t < 6.0; t += 0.61) {
      CAPTURE(name, t);
      const GeneralState s = testing::general_trajectory(n, t);
      const auto lengths_at = [&](double time) {
        return leg_lengths(mech, testing::general_trajectory(n, time).q.head<6>());
      };
      const auto rates_at = [&](double time) {
        const GeneralState moved = testing::general_trajectory(n, time);
        return leg_rates(mech, moved.q.head<6>(), moved.qd.head<6>());
      };
      check_close("L̇", leg_rates(mech, s.q.head<6>(), s.qd.head<6>()), central_difference(lengths_at, t, kTimeStep),
                  kTimeDerivativeTolerance);
      check_close("L̈", leg_accelerations(mech, s.q.head<6>(), s.qd.head<6>(), s.qdd.head<6>()),
                  central_difference(rates_at, t, kTimeStep), kTimeDerivativeTolerance);

      const BodyMotion motion = motion_at(t);
      REQUIRE(motion.bodies.size() == static_cast<std::size_t>(1 + n));
      for (std::size_t k = 0; k < motion.bodies.size(); ++k) {
        CAPTURE(k);
        const BodyState& body = motion.bodies[k];
        const auto d_dt = [&](auto member) {
          return central_difference([&](double time) { return member(motion_at(time).bodies[k]); }, t, kTimeStep);
        };
        const Mat3 r_dot = d_dt([](const BodyState& b) { return b.rotation; });
        check_close("ω = vee(Ṙ Rᵀ)", body.omega, testing::vee(r_dot * body.rotation.transpose()),
                    kTimeDerivativeTolerance);
        check_close("α = dω/dt", body.alpha, d_dt([](const BodyState& b) { return b.omega; }),
                    kTimeDerivativeTolerance);
        check_close("ṙ = dr/dt", body.com_velocity, d_dt([](const BodyState& b) { return b.com; }),
                    kTimeDerivativeTolerance);
        check_close("r̈ = dṙ/dt", body.com_acceleration, d_dt([](const BodyState& b) { return b.com_velocity; }),
                    kTimeDerivativeTolerance);
        check_close("R Rᵀ = I", (body.rotation * body.rotation.transpose()).eval(), Mat3::Identity(), 1e-14);
      }
    }
  }
}

TEST_CASE("General mechanisms: actuator power equals dE/dt along a smooth trajectory", "[reference][general]") {
  for (const auto& [name, mech] : random_cases(33)) {
    const int n = mech.ring_count();
    const auto energy_at = [&, n = n](double time) {
      const GeneralState s = testing::general_trajectory(n, time);
      return energy(mech, s.q, s.qd);
    };
    for (double t = 0.0; t <= 10.0; t += 0.25) {
      CAPTURE(name, t);
      const double power = actuator_power(mech, testing::general_trajectory(n, t));
      const double rate = central_difference(energy_at, t, kEnergyStep);
      INFO("actuator power " << power << " W, dE/dt " << rate << " W");
      CHECK(std::abs(power - rate) <= kPowerTolerance);
    }
  }
}

TEST_CASE("General mechanisms: forward dynamics inverts inverse dynamics", "[reference][general]") {
  testing::RandomMechanisms states(34);
  for (const auto& [name, mech] : random_cases(34)) {
    for (int sample = 0; sample < 10; ++sample) {
      const GeneralState s = states.state(mech);
      CAPTURE(name, sample, s.q.transpose(), s.qd.transpose(), s.qdd.transpose());
      // Two backward-stable solves (QR of the leg wrenches, LDLT of M): the round trip loses at most
      // about κ(M) times the rounding of the right-hand side, whose terms are ≲ |M|·(|q̈| + |q̇|² + g0).
      const MatQ mass = mass_matrix(mech, s.q);
      const double scale = 1 + s.qdd.cwiseAbs().maxCoeff() + s.qd.squaredNorm() + mech.gravity;
      const double tolerance = 1e3 * kEps * condition_number(mass) * scale;
      const Efforts efforts = inverse_dynamics(mech, s.q, s.qd, s.qdd);
      REQUIRE(efforts.M.size() == mech.ring_count());
      check_close("q̈ = FD(ID(q̈))", forward_dynamics(mech, s.q, s.qd, efforts.F, efforts.M), s.qdd, tolerance);
    }
  }
}

TEST_CASE("General mechanisms: the mass matrix is symmetric positive definite and carries the kinetic energy",
          "[reference][general]") {
  testing::RandomMechanisms states(35);
  for (const auto& [name, mech] : random_cases(35)) {
    Mechanism weightless = mech;
    weightless.gravity = 0.0;
    for (int sample = 0; sample < 10; ++sample) {
      const GeneralState s = states.state(mech);
      CAPTURE(name, sample, s.q.transpose(), s.qd.transpose());
      const MatQ mass = mass_matrix(mech, s.q);
      REQUIRE(mass.rows() == mech.coordinate_count());
      // Each entry is a sum of O(10) products of O(|M|) terms, rounded: symmetric to ~1e2 ulps of |M|.
      const double largest = mass.cwiseAbs().maxCoeff();
      check_close("M − Mᵀ", mass, mass.transpose(), 1e2 * kEps * largest);
      const Eigen::SelfAdjointEigenSolver<MatQ> eigen(0.5 * (mass + mass.transpose()));
      INFO("eigenvalues " << eigen.eigenvalues().transpose());
      CHECK(eigen.eigenvalues().minCoeff() > 0.0);
      const double kinetic = energy(weightless, s.q, s.qd);
      CHECK(0.5 * s.qd.dot(mass * s.qd) == Approx(kinetic).margin(1e2 * kEps * largest * s.qd.squaredNorm()));
    }
  }
}

TEST_CASE("General mechanisms: h(q, 0) is ∂V/∂q and the velocity terms follow Lagrange's equations",
          "[reference][general]") {
  testing::RandomMechanisms states(36);
  for (const auto& [name, mech] : random_cases(36)) {
    const int size = mech.coordinate_count();
    Mechanism weightless = mech;
    weightless.gravity = 0.0;
    for (int sample = 0; sample < 4; ++sample) {
      const GeneralState s = states.state(mech);
      CAPTURE(name, sample, s.q.transpose(), s.qd.transpose());
      const VecQ rest = VecQ::Zero(size);
      VecQ potential_gradient(size), kinetic_gradient(size);
      for (int j = 0; j < size; ++j) {
        const auto along_j = [&, j](const Mechanism& m, const VecQ& qd) {
          return [&, j](double x) {
            VecQ moved = s.q;
            moved[j] = x;
            return energy(m, moved, qd);
          };
        };
        potential_gradient[j] = central_difference(along_j(mech, rest), s.q[j], kPoseStep);
        kinetic_gradient[j] = central_difference(along_j(weightless, s.qd), s.q[j], kPoseStep);
      }
      check_close("h(q, 0) = ∂V/∂q", bias_forces(mech, s.q, rest), potential_gradient, kGravityTolerance);
      // T = ½ q̇ᵀ M q̇ gives h(q, q̇) − h(q, 0) = Ṁ q̇ − ∂T/∂q; it sees the gyroscopic terms the power
      // balance cannot.
      const MatQ mass_rate =
          central_difference([&](double x) { return mass_matrix(mech, (s.q + x * s.qd).eval()); }, 0.0, kPoseStep);
      const VecQ velocity_terms = bias_forces(mech, s.q, s.qd) - bias_forces(mech, s.q, rest);
      check_close("h(q, q̇) − h(q, 0) = Ṁ q̇ − ∂T/∂q", velocity_terms, (mass_rate * s.qd - kinetic_gradient).eval(),
                  kLagrangeTolerance);
    }
  }
}

TEST_CASE("General mechanisms: forward kinematics recovers random poses from home, inside the assembly mode",
          "[reference][general]") {
  testing::RandomMechanisms states(37);
  for (const auto& [name, mech] : random_cases(37)) {
    if (mech.ring_count() != 0) continue;  // pose-only: one mechanism per layout is enough
    const AssemblyModeMargins home = assembly_mode_margins(mech, Vec6::Zero());
    CHECK(home.leg_lines == Approx(1.0).epsilon(1e-12));
    CHECK(home.base_clearance == Approx(1.0).epsilon(1e-12));
    CHECK(home.facing == Approx(1.0).epsilon(1e-12));
    for (int sample = 0; sample < 20; ++sample) {
      const Vec6 pose = states.state(mech).q.head<6>();
      CAPTURE(name, sample, pose.transpose());
      const FkResult fk = forward_kinematics(mech, leg_lengths(mech, pose), Vec6::Zero());
      INFO("iterations " << fk.iterations << ", residual " << fk.residual);
      CHECK(fk.converged);
      check_close("pose", fk.pose, pose, kFkPoseTolerance);
      // Near home the pose stays in the machine's assembly mode, whose margins are 1 at home by definition.
      CHECK(assembly_mode_margins(mech, fk.pose).min() > 0);
    }
  }
}

TEST_CASE("An off-centre cabin at rest loads its ring motors with its gravity moment", "[reference][general]") {
  // Closed form: a cabin of mass m whose mass centre sits ℓ above the turntable centre on its own z axis.
  // Turned by θ about a horizontal axis e through C, its centre is at ρ = ℓ (R ez) from C and its weight
  // −m g0 ez has the moment ρ × (−m g0 ez) about C, which the motor holds: M = −e · (ρ × (−m g0 ez)).
  // For e = ex and ρ = ℓ (0, −sin θ, cos θ) that is −m g0 ℓ sin θ.
  testing::RandomMechanisms random(38);
  const double ell = 0.12, theta = 0.7, g0 = 9.80665;
  Mechanism mech = random.mechanism(HingeLayout::SixSix, 0);
  mech.gravity = g0;
  const MassProperties frame{30.0, Mat3::Identity() * 4.0, Vec3::Zero()};
  const MassProperties cabin{90.0, Mat3::Identity() * 9.0, Vec3(0.0, 0.0, ell)};
  const double expected = -cabin.mass * g0 * ell * std::sin(theta);
  // The torques are sums of O(1e2 N·m) products: a few ulps of that.
  constexpr double kTorqueTolerance = 1e-12;
  // Ring torques and leg forces at rest with one ring coordinate turned by θ. Whatever the rings do,
  // the legs carry the whole weight: Σ F_i s_i,z (s_i is row i of ∂L/∂(q1..q3)).
  const auto efforts_at_rest = [&](int turned_coordinate) {
    const VecQ rest = VecQ::Zero(mech.coordinate_count());
    VecQ q = rest;
    q[turned_coordinate] = theta;
    const Efforts e = inverse_dynamics(mech, q, rest, rest);
    double weight = mech.platform->mass * g0;
    for (const Ring& ring : mech.rings) weight += ring.body.mass * g0;
    CHECK(e.F.dot(leg_jacobian(mech, q.head<6>()).col(2)) == Approx(weight).epsilon(1e-12));
    return e;
  };

  SECTION("one ring about x at q7 = θ: M1 = −m g0 ℓ sin θ") {
    mech.rings = {Ring{Vec3::UnitX(), cabin}};
    CHECK(std::abs(efforts_at_rest(6).M[0] - expected) <= kTorqueTolerance);
  }
  SECTION("rings about x, y with the cabin inner, at q8 = θ: the middle motor holds it, the outer one nothing") {
    // ρ = ℓ Ry(θ) ez = ℓ (sin θ, 0, cos θ) about e2 = ey: −m g0 ℓ sin θ again; ρ × ez ⟂ ex.
    mech.rings = {Ring{Vec3::UnitX(), frame}, Ring{Vec3::UnitY(), cabin}};
    const Efforts e = efforts_at_rest(7);
    CHECK(std::abs(e.M[1] - expected) <= kTorqueTolerance);
    CHECK(std::abs(e.M[0]) <= kTorqueTolerance);
  }
  SECTION("the same at q7 = θ: the outer motor carries the cabin's moment, the middle one nothing") {
    mech.rings = {Ring{Vec3::UnitX(), frame}, Ring{Vec3::UnitY(), cabin}};
    const Efforts e = efforts_at_rest(6);
    CHECK(std::abs(e.M[0] - expected) <= kTorqueTolerance);
    CHECK(std::abs(e.M[1]) <= kTorqueTolerance);  // e2 = Rx(θ) ey lies in the plane of ρ and ez
  }
}

TEST_CASE("The gimbal determinant is cos q8 for the default axes and depends on q8 alone", "[reference][general]") {
  const Mechanism defaults = mechanism_of(params::default_params());
  testing::RandomStates default_states(39);
  for (int sample = 0; sample < 50; ++sample) {
    const testing::State s = default_states.state();
    CAPTURE(sample, s.q.transpose());
    // A 3×3 determinant of rotated unit vectors: a few roundings of O(1) terms.
    CHECK(std::abs(gimbal_determinant(defaults, s.q) - std::cos(s.q[7])) <= 1e-14);
  }
  // For any axes det[R_P u1, R_1 u2, R_2 u3] = det[u1, u2, Rot(u2, q8) u3]: R_P is a rotation, Rot(u1, q7)
  // fixes u1 and Rot(u2, q8)... so neither the pose nor q7, q9 change it.
  testing::RandomMechanisms random(40);
  for (int sample = 0; sample < 20; ++sample) {
    const Mechanism mech = random.mechanism(HingeLayout::SixSix, 3);
    GeneralState a = random.state(mech), b = random.state(mech);
    b.q[7] = a.q[7];
    CAPTURE(sample, a.q.transpose(), b.q.transpose());
    CHECK(std::abs(gimbal_determinant(mech, a.q) - gimbal_determinant(mech, b.q)) <= 1e-14);
    Mat3 w;
    w << mech.rings[0].axis, mech.rings[1].axis, axis_rotation(mech.rings[1].axis, a.q[7]) * mech.rings[2].axis;
    CHECK(std::abs(gimbal_determinant(mech, a.q) - w.determinant()) <= 1e-14);
  }
  SECTION("fewer than three rings: no gimbal singularity, the determinant is 1") {
    for (int n = 0; n < 3; ++n) {
      const Mechanism mech = random.mechanism(HingeLayout::SixSix, n);
      CHECK(gimbal_determinant(mech, random.state(mech).q) == 1.0);
    }
  }
}

TEST_CASE("Rodrigues' rotation about the coordinate axes is Rx, Ry, Rz", "[reference][general]") {
  for (double angle = -3.0; angle <= 3.0; angle += 0.5) {
    CAPTURE(angle);
    check_close("Rot(ex)", axis_rotation(Vec3::UnitX(), angle), rot_x(angle), 1e-15);
    check_close("Rot(ey)", axis_rotation(Vec3::UnitY(), angle), rot_y(angle), 1e-15);
    check_close("Rot(ez)", axis_rotation(Vec3::UnitZ(), angle), rot_z(angle), 1e-15);
  }
}

TEST_CASE("Wrong argument sizes and a missing platform are refused with a clear message", "[reference][general]") {
  testing::RandomMechanisms random(41);
  const Mechanism two_rings = random.mechanism(HingeLayout::SixSix, 2);
  const VecQ nine = VecQ::Zero(9), eight = VecQ::Zero(8);
  CHECK_THROWS_WITH(inverse_dynamics(two_rings, nine, nine, nine),
                    Catch::Contains("q has 9 entries") && Catch::Contains("needs 8"));
  CHECK_THROWS_AS(mass_matrix(two_rings, nine), std::invalid_argument);
  CHECK_THROWS_AS(gimbal_determinant(two_rings, nine), std::invalid_argument);
  CHECK_THROWS_WITH(forward_dynamics(two_rings, eight, eight, Vec6::Zero(), VecM::Zero(3)), Catch::Contains("M has 3"));
  Mechanism kinematics_only = two_rings;
  kinematics_only.platform.reset();
  CHECK_THROWS_AS(energy(kinematics_only, eight, eight), flightsim::params::InputError);
  CHECK_THROWS_WITH(inverse_dynamics(kinematics_only, eight, eight, eight), Catch::Contains("\"platform\""));
  CHECK_NOTHROW(leg_lengths(kinematics_only, Vec6::Zero()));
  CHECK_NOTHROW(body_motion(kinematics_only, eight, eight, eight));
}
