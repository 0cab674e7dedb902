// Output - computing the run's report from samples and rendering it as markdown.
#include "runtime/output/report.h"

#include <cmath>
#include <iterator>
#include <numbers>

#include <fmt/format.h>

#include "runtime/engine/conditioning.h"
#include "runtime/output/report_numbers.h"
#include "runtime/reference/reference.h"

namespace flightsim {
namespace {

constexpr std::size_t kMaxListedViolations = 20;  // beyond this the text summarizes; the Report keeps all

using report_numbers::num;
using report_numbers::secs;

// Per leg the smallest and largest value of one per-leg field of the samples (F or L), with their times.
template <typename Range>
std::array<Range, 6> leg_ranges(std::span<const Sample> samples, params::Vec6 Sample::*field) {
  std::array<Range, 6> ranges{};
  for (int i = 0; i < 6; ++i) {
    auto& r = ranges[static_cast<std::size_t>(i)];
    r.max = r.min = {(samples.front().*field)[i], samples.front().t};
    for (const Sample& s : samples) {
      if ((s.*field)[i] > r.max.value) r.max = {(s.*field)[i], s.t};
      if ((s.*field)[i] < r.min.value) r.min = {(s.*field)[i], s.t};
    }
  }
  return ranges;
}

std::vector<Extreme> ring_torque_extremes(std::span<const Sample> samples) {
  std::vector<Extreme> extremes(static_cast<std::size_t>(samples.front().M.size()));
  for (int k = 0; k < samples.front().M.size(); ++k) {
    auto& e = extremes[static_cast<std::size_t>(k)];
    e = {samples.front().M[k], samples.front().t};
    for (const Sample& s : samples)
      if (std::abs(s.M[k]) > std::abs(e.value)) e = {s.M[k], s.t};
  }
  return extremes;
}

std::optional<GimbalApproach> gimbal_approach(const params::Params& params, std::span<const Sample> samples) {
  if (params.rings.size() != 3) return std::nullopt;
  const ref::Mechanism mech = ref::mechanism_of(params);
  const auto approach_at = [&mech](const Sample& s) {
    return GimbalApproach{std::abs(ref::gimbal_determinant(mech, s.q)), s.t, s.q.tail<3>()};
  };
  GimbalApproach g = approach_at(samples.front());
  for (const Sample& s : samples) {
    const GimbalApproach here = approach_at(s);
    if (here.min_abs_determinant < g.min_abs_determinant) g = here;
  }
  return g;
}

LegConditioning leg_conditioning(const params::Params& params, std::span<const Sample> samples) {
  LegConditioning worst;
  const ref::Mechanism mech = ref::mechanism_of(params);
  for (const Sample& s : samples) {
    const double condition = condition_number(ref::leg_jacobian(mech, s.q.head<6>()));
    if (condition > worst.max_condition || std::isnan(condition)) worst = {condition, s.t};
  }
  return worst;
}

// MODEL.md "Inverse dynamics": the coupled model against the paper's eq. 24/25 simplification.
CouplingEffect coupling_effect(const params::Params& params, std::span<const Sample> samples,
                               const ProgressFunction& progress) {
  constexpr std::size_t kProgressStride = 1024;
  CouplingEffect c;
  const ref::Mechanism mech = ref::mechanism_of(params);
  for (const Sample& s : samples) {
    const auto k = static_cast<std::size_t>(&s - samples.data());
    if (progress && k % kProgressStride == 0) progress(k, samples.size());
    const params::Vec6 full = ref::inverse_dynamics(mech, s.q, s.qd, s.qdd, ref::Coupling::Full).F;
    const params::Vec6 paper = ref::inverse_dynamics(mech, s.q, s.qd, s.qdd, ref::Coupling::PaperNeglected).F;
    for (int i = 0; i < 6; ++i) {
      const double d = std::abs(full[i] - paper[i]);
      if (d > c.max_difference) {
        c.max_difference = d;
        c.leg = i + 1;
        c.t = s.t;
      }
      c.max_abs_force = std::max(c.max_abs_force, std::abs(s.F[i]));
    }
  }
  if (c.leg == 0) {  // no difference anywhere
    c.leg = 1;
    c.t = samples.front().t;
  }
  c.percent = c.max_abs_force > 0.0 ? 100.0 * c.max_difference / c.max_abs_force : 0.0;
  return c;
}

NonFiniteSamples non_finite_samples(std::span<const Sample> samples) {
  NonFiniteSamples n;
  for (const Sample& s : samples) {
    const bool finite = s.L.allFinite() && s.Ld.allFinite() && s.F.allFinite() && s.M.allFinite();
    if (finite) continue;
    if (n.count == 0) n.first_t = s.t;
    ++n.count;
  }
  return n;
}

}  // namespace

std::vector<LimitViolation> find_limit_violations(std::span<const Sample> samples, const params::LegLimits& limits) {
  std::vector<LimitViolation> violations;
  for (int i = 0; i < 6; ++i) {
    std::optional<LimitViolation> run;
    for (const Sample& s : samples) {
      const double length = s.L[i];
      const bool below = length < limits.leg_min;
      const bool outside = below || length > limits.leg_max;
      if (run && (!outside || below != run->below_min)) {
        violations.push_back(*run);
        run.reset();
      }
      if (!outside) continue;
      if (!run) run = LimitViolation{i + 1, below, below ? limits.leg_min : limits.leg_max, s.t, s.t, 0, {length, s.t}};
      run->t_end = s.t;
      ++run->samples;
      if (below ? length < run->worst.value : length > run->worst.value) run->worst = {length, s.t};
    }
    if (run) violations.push_back(*run);
  }
  return violations;
}

Report compute_report(const params::Params& params, std::span<const Sample> samples, const ReportContext& context,
                      const ProgressFunction& progress) {
  Report r;
  r.context = context;
  r.sample_count = samples.size();
  if (samples.empty()) return r;
  r.duration = samples.back().t;
  r.leg_forces = leg_ranges<LegForceRange>(samples, &Sample::F);
  for (const params::RingParams& ring : params.rings) r.ring_names.push_back(ring.name);
  r.ring_torques = ring_torque_extremes(samples);
  r.leg_lengths = leg_ranges<LegLengthRange>(samples, &Sample::L);
  r.limits = params.limits;
  if (params.limits) r.violations = find_limit_violations(samples, *params.limits);
  r.gimbal = gimbal_approach(params, samples);
  r.conditioning = leg_conditioning(params, samples);
  r.coupling = coupling_effect(params, samples, progress);
  r.non_finite = non_finite_samples(samples);
  return r;
}

namespace {

void format_forces(fmt::memory_buffer& b, const Report& r) {
  auto out = std::back_inserter(b);
  fmt::format_to(out, "## Leg forces (N; F > 0: the leg pushes the platform away from the base)\n\n");
  fmt::format_to(out, "| leg | max F (N) | at t (s) | min F (N) | at t (s) |\n|---|---|---|---|---|\n");
  std::size_t hi = 0, lo = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& f = r.leg_forces[i];
    fmt::format_to(out, "| {} | {} | {} | {} | {} |\n", i + 1, num(f.max.value), secs(f.max.t), num(f.min.value),
                   secs(f.min.t));
    if (f.max.value > r.leg_forces[hi].max.value) hi = i;
    if (f.min.value < r.leg_forces[lo].min.value) lo = i;
  }
  fmt::format_to(out, "\nLargest leg force: {} N (leg {}, t = {} s). Smallest: {} N (leg {}, t = {} s).\n\n",
                 num(r.leg_forces[hi].max.value), hi + 1, secs(r.leg_forces[hi].max.t), num(r.leg_forces[lo].min.value),
                 lo + 1, secs(r.leg_forces[lo].min.t));
  if (r.ring_torques.empty()) return;
  fmt::format_to(out, "## Ring torques (N·m, about each ring's joint axis)\n\n");
  fmt::format_to(out, "| ring | largest abs M (N·m) | signed M (N·m) | at t (s) |\n|---|---|---|---|\n");
  for (std::size_t k = 0; k < r.ring_torques.size(); ++k) {
    const auto& m = r.ring_torques[k];
    fmt::format_to(out, "| M{} ({}) | {} | {} | {} |\n", k + 1, r.ring_names[k], num(std::abs(m.value)), num(m.value),
                   secs(m.t));
  }
  fmt::format_to(out, "\n");
}

void format_violations(fmt::memory_buffer& b, const Report& r) {
  auto out = std::back_inserter(b);
  if (!r.limits) return;
  if (r.violations.empty()) {
    fmt::format_to(out, "No leg leaves the limits.\n\n");
    return;
  }
  std::size_t violating_samples = 0;
  for (const auto& v : r.violations) violating_samples += v.samples;
  fmt::format_to(out, "**Limit violations**: {} interval(s), {} leg-sample(s) outside the limits.\n\n",
                 r.violations.size(), violating_samples);
  fmt::format_to(out,
                 "| leg | limit | from t (s) | to t (s) | samples | worst L (m) | at t (s) |\n"
                 "|---|---|---|---|---|---|---|\n");
  for (std::size_t n = 0; n < r.violations.size() && n < kMaxListedViolations; ++n) {
    const auto& v = r.violations[n];
    fmt::format_to(out, "| {} | {} {} m | {} | {} | {} | {} | {} |\n", v.leg,
                   v.below_min ? "below leg_min" : "above leg_max", num(v.limit), secs(v.t_start), secs(v.t_end),
                   v.samples, num(v.worst.value), secs(v.worst.t));
  }
  if (r.violations.size() > kMaxListedViolations)
    fmt::format_to(out, "\n... and {} more interval(s) (see trajectory.csv).\n",
                   r.violations.size() - kMaxListedViolations);
  fmt::format_to(out, "\n");
}

void format_lengths(fmt::memory_buffer& b, const Report& r) {
  auto out = std::back_inserter(b);
  fmt::format_to(out, "## Leg lengths (m)\n\n");
  if (r.limits)
    fmt::format_to(out, "Limits from the parameters: leg_min = {} m, leg_max = {} m.\n\n", num(r.limits->leg_min),
                   num(r.limits->leg_max));
  else
    fmt::format_to(out, "The parameters set no leg limits.\n\n");
  fmt::format_to(out,
                 "| leg | min L (m) | at t (s) | max L (m) | at t (s) | within limits |\n"
                 "|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& l = r.leg_lengths[i];
    const char* within = !r.limits                                                                ? "n/a"
                         : (l.min.value >= r.limits->leg_min && l.max.value <= r.limits->leg_max) ? "yes"
                                                                                                  : "**no**";
    fmt::format_to(out, "| {} | {} | {} | {} | {} | {} |\n", i + 1, num(l.min.value), secs(l.min.t), num(l.max.value),
                   secs(l.max.t), within);
  }
  fmt::format_to(out, "\n");
  format_violations(b, r);
}

void format_gimbal(fmt::memory_buffer& b, const GimbalApproach& g) {
  auto out = std::back_inserter(b);
  const params::Vec3 degrees = g.ring_angles * (180.0 / std::numbers::pi);
  fmt::format_to(out, "## Gimbal singularity (two ring axes aligned: det W = 0)\n\n");
  fmt::format_to(out,
                 "W has the three ring axes as columns (|det W| = |cos q8| for the default axes). Closest approach: "
                 "min |det W| = {} at t = {} s, where q7, q8, q9 = {}, {}, {} rad ({}°, {}°, {}°).\n\n",
                 num(g.min_abs_determinant), secs(g.t), num(g.ring_angles[0]), num(g.ring_angles[1]),
                 num(g.ring_angles[2]), num(degrees[0]), num(degrees[1]), num(degrees[2]));
  if (g.min_abs_determinant < kGimbalDeterminant)
    fmt::format_to(out,
                   "**Near the gimbal singularity** (|det W| < {}): two ring axes nearly align there, and ring "
                   "rates for a given cabin rotation grow like 1 / |det W|.\n\n",
                   num(kGimbalDeterminant));
}

void format_gimbal_and_coupling(fmt::memory_buffer& b, const Report& r) {
  auto out = std::back_inserter(b);
  if (r.gimbal) format_gimbal(b, *r.gimbal);
  const auto& k = r.conditioning;
  fmt::format_to(out, "## Leg singularity\n\n");
  fmt::format_to(out, "Largest leg-Jacobian condition number: {} at t = {} s{}.\n\n", num(k.max_condition), secs(k.t),
                 k.max_condition > kNearSingularCondition
                     ? fmt::format(" — **near a leg singularity** (> {}): leg forces around that time are amplified "
                                   "and sensitive to errors in the pose",
                                   num(kNearSingularCondition))
                     : fmt::format(" (well conditioned: warnings start above {})", num(kNearSingularCondition)));
  const auto& c = r.coupling;
  fmt::format_to(out, "## Coupling the paper neglects\n\n");
  fmt::format_to(out,
                 "Leg forces recomputed by the reference model with the rings' angular-momentum rates dropped "
                 "from the moment balance (paper eq. 24/25) differ from the coupled model (docs/model.md) by at most "
                 "{} N (leg {}, t = {} s), which is {} % of the largest |F| of the run ({} N).\n",
                 num(c.max_difference), c.leg, secs(c.t), num(c.percent), num(c.max_abs_force));
}

}  // namespace

std::string format_report(const Report& r) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "# flightsim simulation report\n\n");
  fmt::format_to(out, "- motion: {}\n- parameters: {}\n- engine: {}\n", r.context.motion_label, r.context.params_label,
                 r.context.engine_label);
  fmt::format_to(out, "- samples: {} (t = 0 s to {} s at {} Hz)\n\n", r.sample_count, secs(r.duration),
                 num(r.context.rate));
  if (r.sample_count == 0) return fmt::to_string(b);
  if (r.non_finite.count > 0)
    fmt::format_to(out,
                   "**Numerical failure**: {} sample(s) with non-finite lengths, rates, forces or torques, the "
                   "first at t = {} s (singular leg system?); extremes below may be NaN.\n\n",
                   r.non_finite.count, secs(r.non_finite.first_t));
  format_forces(b, r);
  format_lengths(b, r);
  format_gimbal_and_coupling(b, r);
  if (r.tracking) fmt::format_to(out, "{}", format_tracking_report(*r.tracking));
  return fmt::to_string(b);
}

}  // namespace flightsim
