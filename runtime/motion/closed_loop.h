// Motion - the closed-loop source: the mechanism integrated with fixed-step RK4 under a
// computed-torque controller that tracks a prescribed motion (`flightsim simulate --dynamics forward`).
//
// Plant (MODEL.md "Forward dynamics"): M(q) q̈ + h(q, q̇) = (J_Lᵀ F ; M1, M2, M3), solved for q̈ by
// Solver::forward_dynamics. Controller: feed-forward from inverse dynamics at the commanded
// acceleration, with PD feedback on the joint errors,
//     q̈* = q̈_ref + Kd (q̇_ref − q̇) + Kp (q_ref − q),     (F, M) = Solver::inverse_dynamics(q, q̇, q̈*).
// Plant and controller share one model, and forward dynamics of inverse dynamics is the identity, so
// every coordinate's error e = q_ref − q obeys ë + Kd ė + Kp e = 0. With Kd = 2√Kp (critical damping,
// ωn = √Kp) and ė(0) = 0 this is e(t) = e(0) (1 + ωn t) e^{−ωn t}: the defaults (Kp = 100 /s²,
// Kd = 20 /s) shrink an initial error by 4e-8 after 2 s. The law is evaluated at every RK4 stage (a
// continuous-time controller), so the run tracks the reference up to RK4's O(h⁴) error.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "runtime/engine/solver.h"
#include "runtime/motion/motion.h"
#include "runtime/motion/run.h"
#include "runtime/motion/sampling.h"

namespace flightsim {

/// The mechanism's state x = (q, q̇) of length 2 (6 + n): q (m, rad) in rows 0..5+n, then q̇ (m/s, rad/s).
using MechanismState = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 18, 1>;

/// Default gains: critically damped with ωn = 10 rad/s.
inline constexpr double kDefaultKp = 100.0;  ///< 1/s²
inline constexpr double kDefaultKd = 20.0;   ///< 1/s
/// Default RK4 steps per sample interval (100 Hz samples: h = 2.5 ms, ωn h = 0.025).
inline constexpr int kDefaultSubsteps = 4;
/// Upper bound on --substeps (beyond it rounding, not truncation, dominates at any sensible rate).
inline constexpr int kMaxSubsteps = 1000;

/// PD gains of the tracking law, the same for every coordinate. Both >= 0 and finite.
struct TrackingGains {
  double kp = kDefaultKp;  ///< 1/s²: acceleration per unit position error
  double kd = kDefaultKd;  ///< 1/s: acceleration per unit rate error
};

/// Everything `--dynamics forward` adds to the options of `simulate`.
struct ClosedLoopOptions {
  TrackingGains gains;
  int substeps = kDefaultSubsteps;  ///< RK4 steps per sample interval, 1..kMaxSubsteps
  params::VecQ perturbation;        ///< empty (none), or 6 + n values added to q_ref(0) (m, rad); q̇(0) = q̇_ref(0)
};

/// Efforts (F in N, M in N·m) as a function of time (s) and state.
using EffortLaw = std::function<params::Efforts(double t, const params::VecQ& q, const params::VecQ& qd)>;

/// ẋ = (q̇, q̈) with q̈ = solver.forward_dynamics(q, q̇, F, M) for (F, M) = law(t, q, q̇).
MechanismState state_rate(const Solver& solver, const EffortLaw& law, double t, const MechanismState& x);

/// `steps` (>= 0) RK4 steps of h (s) of the forward dynamics under `law`, from x0 at t0.
MechanismState integrate_forward_dynamics(const Solver& solver, const EffortLaw& law, double t0,
                                          const MechanismState& x0, double h, int steps);

/// The tracking law's commanded acceleration q̈* = q̈_ref + Kd (q̇_ref − q̇) + Kp (q_ref − q).
params::VecQ commanded_acceleration(const MotionState& reference, const params::VecQ& q, const params::VecQ& qd,
                                    const TrackingGains& gains);

/// The computed-torque law: (F, M) = solver.inverse_dynamics(q, q̇, q̈*) with the reference at time t.
/// The returned law refers to `solver` and `reference`, which must outlive it.
EffortLaw tracking_law(const Solver& solver, const MotionFunction& reference, const TrackingGains& gains);

/// Smallest number of RK4 steps per sample interval (at `rate` Hz) for which both eigenvalues λ of the
/// error dynamics s² + Kd s + Kp lie in RK4's stability region (|R(hλ)| <= 1, rk4.h); kMaxSubsteps + 1
/// when even kMaxSubsteps is not enough.
int min_stable_substeps(const TrackingGains& gains, double rate);

/// The slowest decay rate of the error dynamics, min over its eigenvalues λ of −Re λ (1/s); 0 when Kp = 0
/// (a position error then persists). An error shrinks roughly like e^{−rate·t}.
double slowest_error_decay_rate(const TrackingGains& gains);

/// The one check of the closed-loop options (the CLI only parses them). Throws params::InputError naming
/// --kp, --kd, --substeps or --perturb when a gain is negative or not finite, substeps is outside
/// 1..kMaxSubsteps or below min_stable_substeps, or a perturbation is not finite or has not
/// `coordinates` (6 + n) values.
void check_closed_loop_options(const ClosedLoopOptions& options, double rate, int coordinates);

/// RK4 steps of a closed-loop run over `samples` (>= 1) grid times: (samples − 1) · substeps.
std::size_t rk4_steps(const ClosedLoopOptions& options, std::size_t samples);

/// Integrates the closed loop over `grid` from q(0) = q_ref(0) + perturbation, q̇(0) = q̇_ref(0), with
/// options.substeps RK4 steps between samples. Preconditions: check_closed_loop_options passed.
/// Per grid time the Run holds the simulated q, q̇, q̈ = forward_dynamics(q, q̇, F, M), L and L̇ of that
/// pose and the efforts F, M the controller applied, and the tracking error q_ref − q. A state that
/// becomes non-finite stays so; those samples are non-finite (the report counts them).
/// `progress` (may be empty) is called now and then with (samples done, samples in total).
Run simulate_closed_loop(const Solver& solver, const MotionFunction& reference, const SampleGrid& grid,
                         const ClosedLoopOptions& options, const ProgressFunction& progress = {});

}  // namespace flightsim
