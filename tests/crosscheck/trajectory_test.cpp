// Physics checks of the generated solvers along smooth motions: the power balance of MODEL.md (actuator
// power = dE/dt) and leg rates/accelerations against finite differences of the generated leg lengths.
#include "support/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "runtime/reference/reference.h"
#include "support/compare.h"
#include "support/finite_difference.h"
#include "support/generated_params.h"
#include "support/random_state.h"
#include "support/solvers.h"

namespace {

using namespace flightsim;
using test_support::State;
using test_support::WorstCase;

// --- Power balance (MODEL.md "Inverse dynamics": Σ F_i L̇_i + M·q̇_{7..9} = dE/dt, exact for this model).
// dE/dt is a central difference of the generated energy along the analytic trajectory. Bounds used for the
// step: |E| is mostly the potential g0·m·z, 2.62e3 J with the defaults and ≤ 4.3e3 J for any set that
// RandomStates::params() draws (≤ 310 kg at ≤ 1.38 m, g0 ≤ 9.9), hence 5e3 J; |E'''| is the ring kinetic
// energy oscillating at π rad/s, measured ≤ 293 W/s² (defaults) and ≤ 311 W/s² (offset_params.json),
// hence 1e3 W/s².
constexpr double kEnergyScale = 5e3;            // J
constexpr double kEnergyThirdDerivative = 1e3;  // W/s²
// The balanced step (3·eps·|E|/|E'''|)^(1/3) ≈ 1.5e-5 s then gives an error ≲ 1.1e-7 W. The actuator
// power's terms Σ|F_i L̇_i| + Σ|M_k q̇_k| stay above ~1 W along the scenario (the slow and the fast sines
// never stop together), so 1e-6 relative to that gross power (the brief's bound) is ≥ 1e-6 W, above the
// difference error and far below any missing term (a neglected ring gyroscopic torque is O(1 W)).
constexpr double kPowerTolerance = 1e-6;      // relative to the gross power Σ|terms| at the instant
constexpr double kPowerSampleInterval = 0.5;  // s
// The paper's simplification (MODEL.md erratum 6: rings' angular momentum dropped from the leg forces)
// must violate the balance by far more than kPowerTolerance somewhere along the scenario, or the
// balance would not be a check of the coupled model.
constexpr double kNeglectedCouplingFloor = 100 * kPowerTolerance;

// --- L̇ and L̈ against finite differences of leg_lengths along brisk_motion(). Bounds (measured over
// t ∈ [0, 40] s, rounded up ≥ ×2.5): |L| ≤ 1.4 m (leg_max), |L'''| ≤ 0.75 m/s³, |L''''| ≤ 1.93 m/s⁴,
// |L̇| ≤ 0.31 m/s.
constexpr double kLegScale = 1.4;             // m
constexpr double kLegThirdDerivative = 2.0;   // m/s³
constexpr double kLegFourthDerivative = 5.0;  // m/s⁴
constexpr double kLegRateScale = 0.5;         // m/s
// Each tolerance is about ten times the truncation + rounding bound of its difference at the balanced
// step (the test checks that the bound is below the tolerance): first difference of L ≲ 6e-11 m/s,
// second difference of L ≲ 5e-8 m/s², first difference of L̇ ≲ 4e-11 m/s². An error in the symbolic
// differentiation would be O(|L̇|) = O(0.1), eight orders above these.
constexpr double kLegRateTolerance = 1e-9;            // m/s
constexpr double kLegAccelerationTolerance = 5e-7;    // m/s² (second difference of L)
constexpr double kLegRateDerivativeTolerance = 1e-9;  // m/s² (first difference of L̇)
constexpr double kLegSampleInterval = 0.1;            // s
constexpr double kLegDuration = 20.0;                 // s

constexpr std::uint64_t kParamsSeed = 20220401;

/// Σ F_i L̇_i + M·q̇_{7..9} (W) and the sum of the absolute values of its nine terms.
struct ActuatorPower {
  double net, gross;
};

template <typename Solver>
ActuatorPower actuator_power(const Solver& solver, const State& s) {
  const auto efforts = solver.inverse_dynamics(s.q, s.qd, s.qdd);
  const params::Vec6 leg_rates = solver.leg_rates(s.q.head<6>(), s.qd.head<6>());
  const params::Vec6 leg_power = efforts.F.cwiseProduct(leg_rates);
  const params::Vec3 ring_power = efforts.M.cwiseProduct(s.qd.tail<3>());
  return {leg_power.sum() + ring_power.sum(), leg_power.cwiseAbs().sum() + ring_power.cwiseAbs().sum()};
}

template <typename Solver>
void check_power_balance(const Solver& solver, const std::string& label) {
  const test_support::SineMotion paper = test_support::paper_scenario();
  const double step = test_support::balanced_first_step(kEnergyScale, kEnergyThirdDerivative);
  const double difference_error = test_support::first_difference_error(kEnergyScale, kEnergyThirdDerivative, step);
  INFO("step " << step << " s, difference error bound " << difference_error << " W");
  WorstCase worst("power balance " + label + ", max |P - dE/dt| / gross power");
  double smallest_gross = std::numeric_limits<double>::infinity();
  const auto energy = [&](double t) {
    const State s = paper(t);
    return solver.energy(s.q, s.qd);
  };
  for (int n = 0; n * kPowerSampleInterval <= test_support::kPaperDuration; ++n) {
    const double t = n * kPowerSampleInterval;
    const ActuatorPower power = actuator_power(solver, paper(t));
    const double energy_rate = test_support::central_first(energy, t, step);
    const double error = std::abs(power.net - energy_rate) / power.gross;
    INFO("t = " << t << " s: actuator power " << power.net << " W (gross " << power.gross << " W), dE/dt "
                << energy_rate << " W");
    CHECK(difference_error <= kPowerTolerance * power.gross);
    CHECK(error <= kPowerTolerance);
    worst.update(error);
    smallest_gross = std::min(smallest_gross, power.gross);
  }
  worst.report();
  test_support::report("power balance " + label + ", min gross power (W)", smallest_gross);
}

/// Worst power-balance violation (relative to the gross power) of ref::inverse_dynamics with `coupling`,
/// against dE/dt of the generated energy along the paper scenario.
double reference_power_violation(const params::Params& p, ref::Coupling coupling) {
  const test_support::ParameterizedSolver<double> solver{test_support::to_generated<double>(p)};
  const test_support::SineMotion paper = test_support::paper_scenario();
  const double step = test_support::balanced_first_step(kEnergyScale, kEnergyThirdDerivative);
  const auto energy = [&](double t) {
    const State s = paper(t);
    return solver.energy(s.q, s.qd);
  };
  double worst = 0;
  for (int n = 0; n * kPowerSampleInterval <= test_support::kPaperDuration; ++n) {
    const double t = n * kPowerSampleInterval;
    const State s = paper(t);
    const params::Efforts efforts = ref::inverse_dynamics(ref::mechanism_of(p), s.q, s.qd, s.qdd, coupling);
    const params::Vec6 leg_power =
        efforts.F.cwiseProduct(ref::leg_rates(ref::mechanism_of(p), s.q.head<6>(), s.qd.head<6>()));
    const params::Vec3 ring_power = efforts.M.cwiseProduct(s.qd.tail<3>());
    const double gross = leg_power.cwiseAbs().sum() + ring_power.cwiseAbs().sum();
    const double net = leg_power.sum() + ring_power.sum();
    worst = std::max(worst, std::abs(net - test_support::central_first(energy, t, step)) / gross);
  }
  return worst;
}

template <typename Solver>
void check_leg_derivatives(const Solver& solver, const std::string& label) {
  const test_support::SineMotion brisk = test_support::brisk_motion();
  const double rate_step = test_support::balanced_first_step(kLegScale, kLegThirdDerivative);
  const double acceleration_step = test_support::balanced_second_step(kLegScale, kLegFourthDerivative);
  const double rate_derivative_step = test_support::balanced_first_step(kLegRateScale, kLegFourthDerivative);
  // The tolerances must sit above the error model of their differences, else the test proves nothing.
  REQUIRE(test_support::first_difference_error(kLegScale, kLegThirdDerivative, rate_step) * 10 <= kLegRateTolerance);
  REQUIRE(test_support::second_difference_error(kLegScale, kLegFourthDerivative, acceleration_step) * 10 <=
          kLegAccelerationTolerance);
  REQUIRE(test_support::first_difference_error(kLegRateScale, kLegFourthDerivative, rate_derivative_step) * 10 <=
          kLegRateDerivativeTolerance);
  const auto lengths = [&](double t) { return solver.leg_lengths(brisk(t).q.head<6>()); };
  const auto rates = [&](double t) {
    const State s = brisk(t);
    return solver.leg_rates(s.q.head<6>(), s.qd.head<6>());
  };
  WorstCase rate_worst("leg_rates " + label + " vs first difference of leg_lengths, max error (m/s)");
  WorstCase acc_worst("leg_accelerations " + label + " vs second difference of leg_lengths, max error (m/s^2)");
  WorstCase acc_rate_worst("leg_accelerations " + label + " vs first difference of leg_rates, max error (m/s^2)");
  for (int n = 0; n * kLegSampleInterval <= kLegDuration; ++n) {
    const double t = n * kLegSampleInterval;
    const State s = brisk(t);
    const params::Vec6 rate = solver.leg_rates(s.q.head<6>(), s.qd.head<6>());
    const params::Vec6 acceleration = solver.leg_accelerations(s.q.head<6>(), s.qd.head<6>(), s.qdd.head<6>());
    const double errors[3] = {
        (rate - test_support::central_first(lengths, t, rate_step)).cwiseAbs().maxCoeff(),
        (acceleration - test_support::central_second(lengths, t, acceleration_step)).cwiseAbs().maxCoeff(),
        (acceleration - test_support::central_first(rates, t, rate_derivative_step)).cwiseAbs().maxCoeff()};
    INFO("t = " << t << " s\n" << test_support::describe(s));
    CAPTURE(errors[0], errors[1], errors[2]);
    CHECK(errors[0] <= kLegRateTolerance);
    CHECK(errors[1] <= kLegAccelerationTolerance);
    CHECK(errors[2] <= kLegRateDerivativeTolerance);
    rate_worst.update(errors[0]);
    acc_worst.update(errors[1]);
    acc_rate_worst.update(errors[2]);
  }
  for (const WorstCase* w : {&rate_worst, &acc_worst, &acc_rate_worst}) w->report();
}

}  // namespace

TEST_CASE("Actuator power equals dE/dt along the paper scenario with the defaults (gen and gen_default)",
          "[crosscheck]") {
  check_power_balance(test_support::ParameterizedSolver<double>{gen::default_params<double>()}, "gen (defaults)");
  check_power_balance(test_support::BakedSolver<double>{}, "gen_default");
}

TEST_CASE("Actuator power equals dE/dt along the paper scenario with a non-default parameter set", "[crosscheck]") {
  test_support::RandomStates random(kParamsSeed);
  const params::Params p = random.params();
  INFO("seed " << random.seed() << ", parameters:\n" << test_support::describe(p));
  check_power_balance(test_support::ParameterizedSolver<double>{test_support::to_generated<double>(p)},
                      "gen (random parameter set)");
}

TEST_CASE("The power balance resolves the paper's neglected ring coupling", "[crosscheck]") {
  const params::Params p = params::default_params();
  const double coupled = reference_power_violation(p, ref::Coupling::Full);
  const double neglected = reference_power_violation(p, ref::Coupling::PaperNeglected);
  test_support::report("power balance of ref (coupled), max relative violation", coupled);
  test_support::report("power balance of ref with the paper's neglected coupling, max relative violation", neglected);
  CHECK(coupled <= kPowerTolerance);
  CHECK(neglected >= kNeglectedCouplingFloor);
}

TEST_CASE("Generated leg rates and accelerations are the time derivatives of the generated leg lengths",
          "[crosscheck]") {
  test_support::RandomStates random(kParamsSeed);
  const params::Params p = random.params();
  INFO("seed " << random.seed() << ", parameters:\n" << test_support::describe(p));
  check_leg_derivatives(test_support::ParameterizedSolver<double>{gen::default_params<double>()}, "gen (defaults)");
  check_leg_derivatives(test_support::BakedSolver<double>{}, "gen_default");
  check_leg_derivatives(test_support::ParameterizedSolver<double>{test_support::to_generated<double>(p)},
                        "gen (random parameter set)");
}
