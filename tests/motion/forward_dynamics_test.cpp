// Tests - forward dynamics through the Solver facade: FD∘ID round trip (both engines) and energy
// conservation of free motion integrated with RK4 (closed_loop.h, rk4.h).
#include <cmath>
#include <cstdint>
#include <limits>

#include <catch2/catch.hpp>

#include "runtime/motion/closed_loop.h"
#include "runtime/reference/reference.h"
#include "support/random_state.h"

namespace flightsim {
namespace {

// FD∘ID: q̈ → (F, M) → q̈ through two 6×6/9×9 solves; at these states cond(M) ~ 1e2..1e3, so the round
// trip loses at most ~1e3·eps relative to max(1, |q̈|): 1e-10 leaves a wide margin (brief's figure).
constexpr double kRoundTripTolerance = 1e-10;
constexpr std::uint64_t kSeed = 20260707;
constexpr int kRandomStates = 200;

// Energy drift of RK4 on free motion. RK4's local error is O(h⁵) with the quadrature constant 1/2880
// (Simpson's rule, to which RK4 reduces for ẋ = f(t)), and for a motion of angular rate ω the fifth
// derivative scales like ω⁵; the non-symplectic drift then adds up linearly over the run:
//   |ΔE| / E <= kDriftConstant · T · ω · (ω h)⁴ + roundoff,
// roundoff being a random walk of ~16 eps per step (the 9×9 solve and the sums), sqrt(N) · 16 eps.
constexpr double kDriftConstant = 1.0 / 2880.0;
constexpr double kRoundoffPerStep = 16 * std::numeric_limits<double>::epsilon();
constexpr double kDuration = 10.0;      // s
constexpr double kEnergyRate = 1000.0;  // Hz: the brief's 1 kHz

double drift_bound(double omega, double h, double duration) {
  const double steps = duration / h;
  return kDriftConstant * duration * omega * std::pow(omega * h, 4) + std::sqrt(steps) * kRoundoffPerStep;
}

params::Params weightless_params() {
  params::Params p = params::default_params();
  p.gravity = 0.0;
  return p;
}

// A moving start away from the gimbal singularity; ω = 2 rad/s is its largest rate.
MechanismState moving_start() {
  params::Vec9 q, qd;
  q << 0.01, -0.02, 0.03, 0.05, -0.04, 0.1, 0.3, -0.2, 0.5;
  qd << 0.02, -0.01, 0.015, 0.1, -0.05, 0.08, 1.5, -0.8, 2.0;
  MechanismState x(18);
  x << q, qd;
  return x;
}
constexpr double kStartRate = 2.0;  // rad/s, max |q̇| of moving_start()

params::Efforts no_efforts(double, const params::Vec9&, const params::Vec9&) {
  return {params::Vec6::Zero(), params::Vec3::Zero()};
}

// Largest |E(t) − E(0)| / E(0) over the run, sampled every 0.1 s, integrating at `rate` Hz.
double max_relative_drift(const Solver& solver, double rate, double duration) {
  const params::Params& p = solver.params();
  MechanismState x = moving_start();
  const double e0 = ref::energy(ref::mechanism_of(p), x.head<9>(), x.tail<9>());
  const double h = 1.0 / rate;
  const int chunk = static_cast<int>(std::lround(0.1 * rate));
  const int chunks = static_cast<int>(std::lround(duration * rate)) / chunk;
  double worst = 0.0;
  for (int c = 0; c < chunks; ++c) {
    x = integrate_forward_dynamics(solver, no_efforts, c * chunk * h, x, h, chunk);
    worst = std::max(worst, std::abs(ref::energy(ref::mechanism_of(p), x.head<9>(), x.tail<9>()) - e0) / e0);
  }
  return worst;
}

void check_round_trip(const Solver& solver, const test_support::State& s) {
  const params::Efforts e = solver.inverse_dynamics(s.q, s.qd, s.qdd);
  const params::Vec9 qdd = solver.forward_dynamics(s.q, s.qd, e.F, e.M);
  const double scale = std::max(1.0, s.qdd.cwiseAbs().maxCoeff());
  INFO("q = " << s.q.transpose() << "\nqd = " << s.qd.transpose() << "\nqdd = " << s.qdd.transpose()
              << "\nFD(ID) = " << qdd.transpose());
  CHECK((qdd - s.qdd).cwiseAbs().maxCoeff() <= kRoundTripTolerance * scale);
}

}  // namespace

TEST_CASE("Forward dynamics of inverse dynamics returns the accelerations through the facade, both engines",
          "[simulation][forward]") {
  for (const Engine engine : {Engine::Generated, Engine::Reference}) {
    const Solver solver(params::default_params(), engine);
    test_support::RandomStates random(kSeed);
    CAPTURE(random.seed(), engine == Engine::Generated ? "generated" : "reference");
    for (int n = 0; n < kRandomStates; ++n) {
      CAPTURE(n);
      check_round_trip(solver, random.state());
    }
  }
}

TEST_CASE("Free motion with zero actuation and no gravity keeps its energy under RK4 at 1 kHz for 10 s",
          "[simulation][forward][energy]") {
  const double bound = drift_bound(kStartRate, 1.0 / kEnergyRate, kDuration);
  for (const Engine engine : {Engine::Generated, Engine::Reference}) {
    const Solver solver(weightless_params(), engine);
    const double drift = max_relative_drift(solver, kEnergyRate, kDuration);
    CAPTURE(engine == Engine::Generated ? "generated" : "reference", drift, bound);
    CHECK(drift <= bound);
  }
}

TEST_CASE("RK4's energy drift on free motion shrinks like h^4", "[simulation][forward][energy]") {
  // At 250 and 500 Hz the truncation error (~1e-11 .. 1e-12 relative) dwarfs roundoff, so halving h must
  // divide the drift by about 2⁴ = 16; a lower-order slip (a wrong stage weight) would give 2 to 8.
  const Solver solver(weightless_params(), Engine::Generated);
  const double coarse = max_relative_drift(solver, 250.0, kDuration);
  const double fine = max_relative_drift(solver, 500.0, kDuration);
  CAPTURE(coarse, fine, coarse / fine);
  CHECK(coarse <= drift_bound(kStartRate, 1.0 / 250.0, kDuration));
  CHECK(coarse / fine > 12.0);
  CHECK(coarse / fine < 22.0);
}

TEST_CASE("Free fall with gravity keeps kinetic plus potential energy", "[simulation][forward][energy]") {
  // The platform falls 4.9 m in 1 s; legs are massless and unactuated, so nothing but gravity acts.
  constexpr double kFallDuration = 1.0;
  const Solver solver(params::default_params(), Engine::Generated);
  const double drift = max_relative_drift(solver, kEnergyRate, kFallDuration);
  CAPTURE(drift);
  CHECK(drift <= drift_bound(kStartRate, 1.0 / kEnergyRate, kFallDuration));
}

}  // namespace flightsim
