// Motion - RK4 integration of the forward dynamics and the computed-torque tracking loop.
#include "runtime/motion/closed_loop.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "params/params.h"
#include "runtime/motion/rk4.h"

namespace flightsim {
namespace {

constexpr std::size_t kProgressStride = 256;  // samples between progress callbacks

MechanismState make_state(const params::VecQ& q, const params::VecQ& qd) {
  MechanismState x(q.size() + qd.size());
  x << q, qd;
  return x;
}

// Roots of s² + Kd s + Kp: the error dynamics' eigenvalues (complex for Kd² < 4 Kp).
std::array<std::complex<double>, 2> error_eigenvalues(const TrackingGains& gains) {
  const std::complex<double> root = std::sqrt(std::complex<double>(gains.kd * gains.kd - 4.0 * gains.kp, 0.0));
  return {0.5 * (-gains.kd + root), 0.5 * (-gains.kd - root)};
}

bool stable(const TrackingGains& gains, double h) {
  // A little slack above 1 keeps the boundary case λ = 0 (Kp = 0) stable despite rounding in |R|.
  constexpr double kSlack = 1e-12;
  for (const auto lambda : error_eigenvalues(gains))
    if (std::abs(rk4_amplification(h * lambda)) > 1.0 + kSlack) return false;
  return true;
}

void check_gain(double value, const char* flag, const char* unit) {
  if (!std::isfinite(value) || value < 0.0)
    throw params::InputError(
        fmt::format("{}: must be a finite number >= 0 ({}), got {}; a negative gain makes the tracking error grow",
                    flag, unit, value));
}

// The simulated state's sample: q̈ is what the plant does under the applied efforts.
Sample simulated_sample(const Solver& solver, double t, const params::VecQ& q, const params::VecQ& qd,
                        const params::Efforts& efforts) {
  return make_sample(solver, t, {q, qd, solver.forward_dynamics(q, qd, efforts.F, efforts.M)}, efforts);
}

}  // namespace

MechanismState state_rate(const Solver& solver, const EffortLaw& law, double t, const MechanismState& x) {
  const params::VecQ q = x.head(x.size() / 2);
  const params::VecQ qd = x.tail(x.size() / 2);
  const params::Efforts efforts = law(t, q, qd);
  return make_state(qd, solver.forward_dynamics(q, qd, efforts.F, efforts.M));
}

MechanismState integrate_forward_dynamics(const Solver& solver, const EffortLaw& law, double t0,
                                          const MechanismState& x0, double h, int steps) {
  const auto rate = [&solver, &law](double t, const MechanismState& x) { return state_rate(solver, law, t, x); };
  MechanismState x = x0;
  for (int n = 0; n < steps; ++n) x = rk4_step(rate, t0 + n * h, x, h);  // t0 + n h: no accumulated rounding
  return x;
}

params::VecQ commanded_acceleration(const MotionState& reference, const params::VecQ& q, const params::VecQ& qd,
                                    const TrackingGains& gains) {
  return reference.qdd + gains.kd * (reference.qd - qd) + gains.kp * (reference.q - q);
}

EffortLaw tracking_law(const Solver& solver, const MotionFunction& reference, const TrackingGains& gains) {
  return [&solver, &reference, gains](double t, const params::VecQ& q, const params::VecQ& qd) {
    return solver.inverse_dynamics(q, qd, commanded_acceleration(reference(t), q, qd, gains));
  };
}

int min_stable_substeps(const TrackingGains& gains, double rate) {
  for (int n = 1; n <= kMaxSubsteps; ++n)
    if (stable(gains, 1.0 / (rate * n))) return n;
  return kMaxSubsteps + 1;
}

double slowest_error_decay_rate(const TrackingGains& gains) {
  const auto lambda = error_eigenvalues(gains);
  return std::min(-lambda[0].real(), -lambda[1].real());
}

void check_closed_loop_options(const ClosedLoopOptions& options, double rate, int coordinates) {
  check_gain(options.gains.kp, "--kp", "1/s²");
  check_gain(options.gains.kd, "--kd", "1/s");
  if (options.perturbation.size() != 0 && options.perturbation.size() != coordinates)
    throw params::InputError(fmt::format("--perturb: expected {} values (one per coordinate), got {}", coordinates,
                                         options.perturbation.size()));
  for (int i = 0; i < options.perturbation.size(); ++i)
    if (!std::isfinite(options.perturbation[i]))
      throw params::InputError(fmt::format("--perturb: element {} is not finite", i + 1));
  if (options.substeps < 1 || options.substeps > kMaxSubsteps)
    throw params::InputError(
        fmt::format("--substeps: must be a whole number from 1 to {}, got {}", kMaxSubsteps, options.substeps));
  const int needed = min_stable_substeps(options.gains, rate);
  if (options.substeps < needed) {
    const auto lambda = error_eigenvalues(options.gains)[1];
    throw params::InputError(fmt::format(
        "--substeps: {} RK4 steps per sample at {} Hz (h = {:.6g} s) are unstable for the error dynamics of "
        "--kp {} --kd {} (eigenvalue {:.6g}{:+.6g}i /s, |h lambda| = {:.4g}); {}",
        options.substeps, rate, 1.0 / (rate * options.substeps), options.gains.kp, options.gains.kd, lambda.real(),
        lambda.imag(), std::abs(lambda) / (rate * options.substeps),
        needed > kMaxSubsteps ? fmt::format("not even {} are enough: lower the gains", kMaxSubsteps)
                              : fmt::format("use --substeps {} or more", needed)));
  }
}

std::size_t rk4_steps(const ClosedLoopOptions& options, std::size_t samples) {
  return (samples - 1) * static_cast<std::size_t>(options.substeps);
}

Run simulate_closed_loop(const Solver& solver, const MotionFunction& reference, const SampleGrid& grid,
                         const ClosedLoopOptions& options, const ProgressFunction& progress) {
  const EffortLaw law = tracking_law(solver, reference, options.gains);
  const MotionState start = reference(grid.time(0));
  const params::VecQ q0 = options.perturbation.size() == 0 ? start.q : params::VecQ(start.q + options.perturbation);
  MechanismState x = make_state(q0, start.qd);

  Run run;
  run.samples.reserve(grid.count);
  run.tracking_errors.reserve(grid.count);
  for (std::size_t k = 0; k < grid.count; ++k) {
    const double t = grid.time(k);
    const params::VecQ q = x.head(x.size() / 2);
    const params::VecQ qd = x.tail(x.size() / 2);
    run.samples.push_back(simulated_sample(solver, t, q, qd, law(t, q, qd)));
    run.tracking_errors.push_back(reference(t).q - q);
    if (k + 1 < grid.count) {
      // Steps end exactly on the next grid time, so sample times never drift from k / rate.
      const double h = (grid.time(k + 1) - t) / options.substeps;
      x = integrate_forward_dynamics(solver, law, t, x, h, options.substeps);
    }
    if (progress && k % kProgressStride == 0) progress(k, grid.count);
  }
  if (progress) progress(grid.count, grid.count);
  return run;
}

}  // namespace flightsim
