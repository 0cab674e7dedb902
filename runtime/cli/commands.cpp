// ik, fk, id and fd: solver call, leg-limit and finiteness checks, JSON on stdout (see commands.h).
#include "runtime/cli/commands.h"

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "runtime/cli/exit_codes.h"
#include "runtime/cli/leg_limit_check.h"
#include "runtime/engine/conditioning.h"

namespace flightsim::cli {
namespace {

// ordered_json keeps the keys in INTERFACE.md's order ("pose" before "iterations").
using Json = nlohmann::ordered_json;

template <typename Derived>
Json to_array(const Eigen::MatrixBase<Derived>& values) {
  std::vector<double> elements(static_cast<std::size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    elements[static_cast<std::size_t>(i)] = values[i];
  }
  return Json(elements);
}

// Names the first non-finite element, e.g. "F3 = nan", so no NaN is ever printed as a result.
template <typename Derived>
std::optional<std::string> first_non_finite(std::string_view name, const Eigen::MatrixBase<Derived>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return fmt::format("{}{} = {}", name, i + 1, values[i]);
    }
  }
  return std::nullopt;
}

int numerical_failure(std::ostream& err, std::string_view command, std::string_view reason) {
  err << fmt::format("flightsim {}: numerical failure: {}\n", command, reason);
  return kExitNumericalFailure;
}

int non_finite_failure(std::ostream& err, std::string_view command, std::string_view what) {
  return numerical_failure(err, command, fmt::format("non-finite result ({})", what));
}

// id and fd take a full state; the machine cannot be in a pose its legs cannot reach.
std::optional<std::string> pose_limit_violation(const Solver& solver, const params::VecQ& q) {
  const params::Vec6 legs = solver.leg_lengths(q.head<6>());
  if (const auto bad = first_non_finite("L", legs)) {
    return fmt::format("non-finite leg length ({})", *bad);
  }
  if (const auto violation = describe_leg_limit_violations(legs, solver.params().limits)) {
    return "pose outside the leg limits: " + *violation;
  }
  return std::nullopt;
}

std::string iterations_text(int iterations) {
  return fmt::format("{} iteration{}", iterations, iterations == 1 ? "" : "s");
}

void print(std::ostream& out, const Json& result) { out << result.dump() << '\n'; }

/// A valid result near a singularity keeps exit status 0 but is flagged twice: a "warnings" array
/// in the JSON (only when there is a warning, so ordinary results keep INTERFACE.md's keys) and
/// one line per warning on stderr.
void print_flagged(std::ostream& out, std::ostream& err, std::string_view command, Json result,
                   const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) err << fmt::format("flightsim {}: warning: {}\n", command, warning);
  if (!warnings.empty()) result["warnings"] = warnings;
  print(out, result);
}

}  // namespace

int run_ik(const Solver& solver, const params::Vec6& pose, std::ostream& out, std::ostream& err) {
  const params::Vec6 legs = solver.leg_lengths(pose);
  if (const auto bad = first_non_finite("L", legs)) {
    return non_finite_failure(err, "ik", *bad);
  }
  if (const auto violation = describe_leg_limit_violations(legs, solver.params().limits)) {
    return numerical_failure(err, "ik", "pose outside the leg limits: " + *violation);
  }
  print(out, Json{{"L", to_array(legs)}});
  return kExitOk;
}

int run_fk(const Solver& solver, const params::Vec6& legs, const params::Vec6& guess, std::ostream& out,
           std::ostream& err) {
  // Lengths outside the limits have no pose the machine can reach; say so before iterating.
  if (const auto violation = describe_leg_limit_violations(legs, solver.params().limits)) {
    return numerical_failure(err, "fk", "leg lengths outside the leg limits: " + *violation);
  }
  const ref::MachineFkResult machine =
      solver.machine_forward_kinematics(legs, guess, {.tolerance = kFkTolerance, .max_iterations = kFkMaxIterations});
  const ref::FkResult& result = machine.fk;
  if (result.singular) {
    return numerical_failure(err, "fk",
                             fmt::format("singular leg Jacobian after {} (residual {} m)",
                                         iterations_text(result.iterations), result.residual));
  }
  if (!std::isfinite(result.residual)) {
    return numerical_failure(err, "fk",
                             fmt::format("diverged: non-finite residual after {}", iterations_text(result.iterations)));
  }
  if (!result.converged) {
    // A guess outside the machine's mode explains the failure: no path of its legs leads back into it.
    const std::string guess_mode = ref::assembly_mode_violations(ref::assembly_mode_margins(solver.mechanism(), guess));
    return numerical_failure(
        err, "fk",
        fmt::format("not converged: the leg-length path from the guess could not be followed within {} "
                    "(residual {} m, tolerance {} m){}",
                    iterations_text(result.iterations), result.residual, kFkTolerance,
                    guess_mode.empty() ? "" : "; the guess itself is in another assembly mode (" + guess_mode + ")"));
  }
  if (const auto bad = first_non_finite("q", result.pose)) {
    return non_finite_failure(err, "fk", *bad);
  }
  if (!machine.answered()) {
    return numerical_failure(err, "fk",
                             fmt::format("converged to another assembly mode ({}); the machine cannot be in "
                                         "that pose, start from a guess in its own mode (the default is home)",
                                         ref::assembly_mode_violations(machine.margins)));
  }
  print(out, Json{{"pose", to_array(result.pose)}, {"iterations", result.iterations}, {"residual", result.residual}});
  return kExitOk;
}

int run_id(const Solver& solver, const params::VecQ& q, const params::VecQ& qd, const params::VecQ& qdd,
           std::ostream& out, std::ostream& err) {
  if (const auto violation = pose_limit_violation(solver, q)) {
    return numerical_failure(err, "id", *violation);
  }
  // At a singular pose the solve still returns finite numbers (rounding keeps the pivots non-zero),
  // so the conditioning, not finiteness, decides whether the leg forces mean anything.
  const StateConditioning conditioning = conditioning_of(solver, q);
  if (const auto singular = singular_leg_jacobian(conditioning)) {
    return numerical_failure(err, "id", *singular);
  }
  const params::Efforts efforts = solver.inverse_dynamics(q, qd, qdd);
  if (const auto bad = first_non_finite("F", efforts.F)) {
    return non_finite_failure(err, "id", *bad);
  }
  if (const auto bad = first_non_finite("M", efforts.M)) {
    return non_finite_failure(err, "id", *bad);
  }
  print_flagged(out, err, "id", Json{{"F", to_array(efforts.F)}, {"M", to_array(efforts.M)}},
                singularity_warnings(conditioning));
  return kExitOk;
}

int run_fd(const Solver& solver, const params::VecQ& q, const params::VecQ& qd, const params::Vec6& F,
           const params::VecM& M, std::ostream& out, std::ostream& err) {
  if (const auto violation = pose_limit_violation(solver, q)) {
    return numerical_failure(err, "fd", *violation);
  }
  const params::VecQ qdd = solver.forward_dynamics(q, qd, F, M);
  if (const auto bad = first_non_finite("qdd", qdd)) {
    return non_finite_failure(err, "fd", *bad);
  }
  // fd maps F through J_L^T and solves with the mass matrix (SPD everywhere), so no singularity makes
  // q̈ meaningless; the warnings still tell the user where the state is.
  print_flagged(out, err, "fd", Json{{"qdd", to_array(qdd)}}, singularity_warnings(conditioning_of(solver, q)));
  return kExitOk;
}

}  // namespace flightsim::cli
