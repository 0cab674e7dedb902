// Output - computing and rendering the tracking section of a closed-loop run's report.
#include "runtime/output/tracking_report.h"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "runtime/output/report_numbers.h"

namespace flightsim {
namespace {

using report_numbers::num;
using report_numbers::secs;

// The negation catches NaN: a non-finite error never counts as settled.
bool within_threshold(const params::VecQ& error) {
  for (int i = 0; i < error.size(); ++i)
    if (!(std::abs(error[i]) <= kSettledThreshold)) return false;
  return true;
}

std::optional<double> settling_time(const Run& run) {
  std::size_t k = run.tracking_errors.size();
  while (k > 0 && within_threshold(run.tracking_errors[k - 1])) --k;
  if (k == run.tracking_errors.size()) return std::nullopt;
  return run.samples[k].t;
}

std::string unit_of(std::size_t i) { return i < 3 ? "m" : "rad"; }

// " ; M1, M2, M3" for three rings, nothing without rings.
std::string ring_torque_terms(std::size_t rings) {
  std::string terms = rings == 0 ? "" : " ; M1";
  for (std::size_t k = 2; k <= rings; ++k) terms += fmt::format(", M{}", k);
  return terms;
}

}  // namespace

TrackingSummary summarize_tracking(const Run& run, const ClosedLoopOptions& options, double rate) {
  TrackingSummary s;
  s.options = options;
  s.rate = rate;
  s.step = 1.0 / (rate * options.substeps);
  s.rk4_steps = rk4_steps(options, run.samples.size());
  const auto coordinates = static_cast<std::size_t>(run.tracking_errors.front().size());
  if (s.options.perturbation.size() == 0) s.options.perturbation = params::VecQ::Zero(static_cast<int>(coordinates));
  s.largest.resize(coordinates);
  for (std::size_t i = 0; i < coordinates; ++i) {
    auto& largest = s.largest[i];
    largest = {std::abs(run.tracking_errors.front()[static_cast<int>(i)]), run.samples.front().t};
    for (std::size_t k = 0; k < run.tracking_errors.size(); ++k) {
      const double e = std::abs(run.tracking_errors[k][static_cast<int>(i)]);
      if (e > largest.value || (std::isnan(e) && !std::isnan(largest.value))) largest = {e, run.samples[k].t};
    }
  }
  s.final_error = run.tracking_errors.back().cwiseAbs();
  s.settled_at = settling_time(run);
  return s;
}

std::string format_tracking_report(const TrackingSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  const TrackingGains& g = s.options.gains;
  fmt::format_to(out, "\n## Tracking (closed-loop forward dynamics)\n\n");
  fmt::format_to(
      out,
      "Plant: M(q) q̈ + h(q, q̇) = (J_Lᵀ F{}), integrated with fixed-step RK4 "
      "(h = {} s, {} steps per sample, {} steps).\n"
      "Controller (computed torque): q̈* = q̈_ref + Kd (q̇_ref − q̇) + Kp (q_ref − q), "
      "(F, M) = inverse dynamics at (q, q̇, q̈*), with Kp = {} 1/s², Kd = {} 1/s; "
      "the error e = q_ref − q then obeys ë + Kd ė + Kp e = 0.\n"
      "Start: q(0) = q_ref(0) + ({}), q̇(0) = q̇_ref(0).\n\n",
      ring_torque_terms(s.largest.size() - 6), num(s.step), s.options.substeps, s.rk4_steps, num(g.kp), num(g.kd),
      fmt::join(s.options.perturbation.data(), s.options.perturbation.data() + s.options.perturbation.size(), ", "));
  fmt::format_to(out, "| coordinate | largest abs e | at t (s) | final abs e |\n|---|---|---|---|\n");
  for (std::size_t i = 0; i < s.largest.size(); ++i)
    fmt::format_to(out, "| q{} | {} {} | {} | {} {} |\n", i + 1, num(s.largest[i].value), unit_of(i),
                   secs(s.largest[i].t), num(s.final_error[static_cast<int>(i)]), unit_of(i));
  if (s.settled_at)
    fmt::format_to(out, "\nEvery abs e_i stays at or below {} (m, rad) from t = {} s to the end.\n",
                   num(kSettledThreshold), secs(*s.settled_at));
  else
    fmt::format_to(out, "\nThe error does not settle below {} (m, rad) within the run.\n", num(kSettledThreshold));
  return fmt::to_string(b);
}

}  // namespace flightsim
