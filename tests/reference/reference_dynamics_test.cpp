// Reference dynamics and forward kinematics: power balance, forward ∘ inverse dynamics, the mass
// matrix against the kinetic energy, gravity against the potential, velocity terms against Lagrange's
// equations, Newton–Raphson round trips.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "reference/reference_checks.h"
#include "reference/reference_fixtures.h"
#include "runtime/reference/reference.h"

namespace {

using namespace flightsim::ref;
namespace params = flightsim::params;
using flightsim::ref::testing::central_difference;
using flightsim::ref::testing::check_close;
using flightsim::ref::testing::kPoseStep;
using flightsim::ref::testing::State;

// dE/dt by central differences with step kEnergyStep. Truncation kEnergyStep²/6·|E'''|: the paper
// scenario has |E'''| ≲ 5e2 W/s², all_axes_trajectory ≲ 1e4 W/s² (ring kinetic energy ~1e2 J at up
// to ~4 rad/s), i.e. ≤ 7e-7 W; rounding eps·|E|/kEnergyStep with |E| ≈ 2.5e3 J (potential) is 3e-8 W.
// Leg powers are O(10–100 W), so this is a relative check of ~1e-7.
constexpr double kEnergyStep = 2e-5;      // s
constexpr double kPowerTolerance = 1e-5;  // W
// FD ∘ ID: two solves with κ(M)·κ(leg wrenches) ≲ 1e3, |q̈| ~ 1: ~1e3·eps·few ≈ 1e-12.
constexpr double kRoundTripTolerance = 1e-10;
// M entries are O(10–250) and formed by a 6×6 solve: symmetric to ~1e3 ulps of the largest entry.
constexpr double kSymmetryTolerance = 1e-11;
// ½ q̇ᵀ M q̇ vs the energy formula: O(1e3 J) sums rounded a few times.
constexpr double kEnergyIdentityTolerance = 1e-10;
// ∂V/∂q by central differences (step kPoseStep): V is O(2.5e3 J) and smooth on a 1 m scale, truncation
// kPoseStep²/6·|V'''| ≲ 1e-10·2.5e3 and rounding eps·V/kPoseStep ≈ 5e-8 N.
constexpr double kGravityTolerance = 1e-6;  // N or N·m
// Lagrange's velocity terms Ṁ q̇ − ∂T/∂q by central differences (step kPoseStep along q̇ and q_j):
// M entries O(2.5e2) and T O(1e2 J) for |q̇| ~ 3, so truncation ≲ kPoseStep²/6·2.5e2·|q̇|² ≈ 4e-8 and
// rounding ≲ eps·2.5e2·|q̇|²/kPoseStep ≈ 5e-8 (N or N·m), against velocity terms of O(10–100).
constexpr double kLagrangeTolerance = 1e-6;
// FK: residual tolerance 1e-12 m in L maps to ≲ ‖J⁻¹‖·1e-12 ≈ 1e-11 in the pose.
constexpr double kFkPoseTolerance = 1e-10;

// Σ F_i L̇_i + M · q̇_{7..9}: power delivered by the actuators (W).
double actuator_power(const Mechanism& p, const State& s, Coupling coupling) {
  const Efforts efforts = inverse_dynamics(p, s.q, s.qd, s.qdd, coupling);
  return efforts.F.dot(leg_rates(p, s.q.head<6>(), s.qd.head<6>())) + efforts.M.dot(s.qd.tail<3>());
}

template <typename Trajectory>
double energy_rate(const Mechanism& p, const Trajectory& trajectory, double t) {
  return central_difference(
      [&](double time) {
        const State s = trajectory(time);
        return energy(p, s.q, s.qd);
      },
      t, kEnergyStep);
}

template <typename Trajectory>
void check_power_balance(const Mechanism& p, const Trajectory& trajectory, double duration) {
  for (double t = 0.0; t <= duration; t += 0.25) {
    CAPTURE(t);
    const State s = trajectory(t);
    const double power = actuator_power(p, s, Coupling::Full);
    const double rate = energy_rate(p, trajectory, t);
    INFO("actuator power " << power << " W, dE/dt " << rate << " W");
    CHECK(std::abs(power - rate) <= kPowerTolerance);
  }
}

}  // namespace

TEST_CASE("Actuator power equals dE/dt along the paper scenario (defaults)", "[reference]") {
  check_power_balance(mechanism_of(params::default_params()), testing::paper_scenario, 50.0);
}

TEST_CASE("Actuator power equals dE/dt with a centre offset and off-diagonal inertias", "[reference]") {
  SECTION("paper scenario") {
    check_power_balance(mechanism_of(testing::offset_params()), testing::paper_scenario, 50.0);
  }
  SECTION("every coordinate moving") {
    check_power_balance(mechanism_of(testing::offset_params()), testing::all_axes_trajectory, 10.0);
  }
}

TEST_CASE("The paper's neglected ring coupling violates the power balance", "[reference]") {
  // Shows the PaperNeglected variant differs from the model by far more than the FD error.
  const Mechanism p = mechanism_of(params::default_params());
  double worst = 0.0;
  for (double t = 0.0; t <= 50.0; t += 0.25) {
    const State s = testing::paper_scenario(t);
    worst = std::max(
        worst, std::abs(actuator_power(p, s, Coupling::PaperNeglected) - energy_rate(p, testing::paper_scenario, t)));
  }
  INFO("largest power imbalance of the neglected model " << worst << " W");
  CHECK(worst > 1e3 * kPowerTolerance);
}

TEST_CASE("Forward dynamics inverts inverse dynamics at random states", "[reference]") {
  const unsigned seed = 21;
  testing::RandomStates random(seed);
  for (const Mechanism& p : testing::both_mechanisms()) {
    for (int sample = 0; sample < 50; ++sample) {
      const State s = random.state();
      CAPTURE(seed, sample, s.q.transpose(), s.qd.transpose(), s.qdd.transpose());
      const Efforts efforts = inverse_dynamics(p, s.q, s.qd, s.qdd);
      check_close("q̈ = FD(ID(q̈))", forward_dynamics(p, s.q, s.qd, efforts.F, efforts.M), s.qdd, kRoundTripTolerance);
      // And the other way round, from efforts of realistic size (~5e2 N, ~5e1 N·m): the same relative
      // error, so the tolerance scales with those magnitudes.
      const Vec6 legs = Vec6::Constant(450.0) + 100.0 * s.qdd.head<6>();
      const Vec3 torques = 20.0 * s.qd.tail<3>();
      const Vec9 qdd = forward_dynamics(p, s.q, s.qd, legs, torques);
      const Efforts back = inverse_dynamics(p, s.q, s.qd, qdd);
      check_close("F = ID(FD(F))", back.F, legs, 1e3 * kRoundTripTolerance);
      check_close("M = ID(FD(M))", back.M, torques, 1e2 * kRoundTripTolerance);
    }
  }
}

TEST_CASE("The mass matrix is symmetric positive definite and carries the kinetic energy", "[reference]") {
  const unsigned seed = 22;
  testing::RandomStates random(seed);
  for (const Mechanism& p : testing::both_mechanisms()) {
    Mechanism weightless = p;
    weightless.gravity = 0.0;
    for (int sample = 0; sample < 50; ++sample) {
      const State s = random.state();
      CAPTURE(seed, sample, s.q.transpose(), s.qd.transpose());
      const Mat9 mass = mass_matrix(p, s.q);
      check_close("M − Mᵀ", mass, mass.transpose(), kSymmetryTolerance);
      const Eigen::SelfAdjointEigenSolver<Mat9> eigen(0.5 * (mass + mass.transpose()));
      INFO("eigenvalues " << eigen.eigenvalues().transpose());
      CHECK(eigen.eigenvalues().minCoeff() > 0.0);
      CHECK(0.5 * s.qd.dot(mass * s.qd) == Approx(energy(weightless, s.q, s.qd)).margin(kEnergyIdentityTolerance));
    }
  }
}

TEST_CASE("At rest the bias forces are the gradient of the potential energy", "[reference]") {
  const unsigned seed = 23;
  testing::RandomStates random(seed);
  for (const Mechanism& p : testing::both_mechanisms()) {
    for (int sample = 0; sample < 20; ++sample) {
      const State s = random.state();
      CAPTURE(seed, sample, s.q.transpose());
      Vec9 gradient;
      for (int j = 0; j < 9; ++j) {
        gradient[j] = central_difference(
            [&](double x) {
              Vec9 moved = s.q;
              moved[j] = x;
              return energy(p, moved, Vec9::Zero());
            },
            s.q[j], kPoseStep);
      }
      check_close("h(q, 0) = ∂V/∂q", bias_forces(p, s.q, Vec9::Zero()), gradient, kGravityTolerance);
    }
  }
}

TEST_CASE("The velocity terms of h agree with Lagrange's equations of the energy", "[reference]") {
  // With T = ½ q̇ᵀ M(q) q̇, Lagrange gives h(q, q̇) − h(q, 0) = Ṁ q̇ − ∂T/∂q. The gyroscopic moments
  // ω × (J ω) do no work, so the power balance cannot see them; this test does.
  const unsigned seed = 25;
  testing::RandomStates random(seed);
  for (const Mechanism& p : testing::both_mechanisms()) {
    Mechanism weightless = p;
    weightless.gravity = 0.0;
    for (int sample = 0; sample < 20; ++sample) {
      const State s = random.state();
      CAPTURE(seed, sample, s.q.transpose(), s.qd.transpose());
      const Mat9 mass_rate =
          central_difference([&](double x) { return mass_matrix(p, (s.q + x * s.qd).eval()); }, 0.0, kPoseStep);
      Vec9 kinetic_gradient;
      for (int j = 0; j < 9; ++j) {
        kinetic_gradient[j] = central_difference(
            [&](double x) {
              Vec9 moved = s.q;
              moved[j] = x;
              return energy(weightless, moved, s.qd);
            },
            s.q[j], kPoseStep);
      }
      const Vec9 velocity_terms = bias_forces(p, s.q, s.qd) - bias_forces(p, s.q, Vec9::Zero());
      check_close("h(q, q̇) − h(q, 0) = Ṁ q̇ − ∂T/∂q", velocity_terms, (mass_rate * s.qd - kinetic_gradient).eval(),
                  kLagrangeTolerance);
    }
  }
}

TEST_CASE("The paper's neglected coupling changes the leg forces only", "[reference]") {
  const unsigned seed = 26;
  testing::RandomStates random(seed);
  for (int sample = 0; sample < 20; ++sample) {
    const State s = random.state();
    CAPTURE(seed, sample, s.q.transpose(), s.qd.transpose(), s.qdd.transpose());
    const Efforts full = inverse_dynamics(mechanism_of(params::default_params()), s.q, s.qd, s.qdd, Coupling::Full);
    const Efforts neglected =
        inverse_dynamics(mechanism_of(params::default_params()), s.q, s.qd, s.qdd, Coupling::PaperNeglected);
    CHECK(neglected.M == full.M);
    CHECK((neglected.F - full.F).cwiseAbs().maxCoeff() > 1.0);  // N: ring Ḣ of O(10 N·m) over ~0.5 m arms
  }
}

TEST_CASE("Forward kinematics recovers random poses from the home pose", "[reference]") {
  const unsigned seed = 24;
  testing::RandomStates random(seed);
  for (const Mechanism& p : testing::both_mechanisms()) {
    for (int sample = 0; sample < 100; ++sample) {
      const Vec6 pose = random.pose();
      CAPTURE(seed, sample, pose.transpose());
      const FkResult fk = forward_kinematics(p, leg_lengths(p, pose), Vec6::Zero());
      INFO("iterations " << fk.iterations << ", residual " << fk.residual);
      CHECK(fk.converged);
      CHECK_FALSE(fk.singular);
      CHECK(fk.residual <= 1e-12);
      CHECK(fk.iterations <= 10);
      check_close("pose", fk.pose, pose, kFkPoseTolerance);
    }
  }
}

TEST_CASE("Forward kinematics reports what happened as result values", "[reference]") {
  const Mechanism p = mechanism_of(params::default_params());
  Vec6 pose;
  pose << 0.05, -0.04, 0.03, 0.1, -0.2, 0.15;
  const Vec6 legs = leg_lengths(p, pose);
  SECTION("an exact guess needs no step") {
    const FkResult fk = forward_kinematics(p, legs, pose);
    CHECK(fk.converged);
    CHECK(fk.iterations == 0);
  }
  SECTION("too few steps: not converged, residual reported") {
    const FkResult fk = forward_kinematics(p, legs, Vec6::Zero(), 1);
    CHECK_FALSE(fk.converged);
    CHECK(fk.iterations == 1);
    CHECK(fk.residual > 1e-12);
    CHECK(fk.residual == Approx((leg_lengths(p, fk.pose) - legs).cwiseAbs().maxCoeff()));
  }
  SECTION("a singular Jacobian stops the iteration") {
    // A platform that is a scaled copy of the base (n1·n2 = m1·m2) is singular at home; parse_params
    // rejects such a file, so the value is built directly.
    const params::Hexagon sides = *params::default_params().hexagon;
    const Mechanism degenerate = mechanism_of(
        params::with_hexagon(params::default_params(), {sides.n1, sides.m1, sides.n2, sides.n1 * sides.n2 / sides.m1}));
    const FkResult fk = forward_kinematics(degenerate, leg_lengths(degenerate, pose), Vec6::Zero());
    CHECK(fk.singular);
    CHECK_FALSE(fk.converged);
    CHECK(fk.iterations == 0);
  }
}
