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
std::optional<std::string> first_non_finite(std::string_view name,
                                            const Eigen::MatrixBase<Derived>& values) {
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
std::optional<std::string> pose_limit_violation(const Solver& solver, const ref::Vec9& q) {
  const ref::Vec6 legs = solver.leg_lengths(q.head<6>());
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

}  // namespace

int run_ik(const Solver& solver, const ref::Vec6& pose, std::ostream& out, std::ostream& err) {
  const ref::Vec6 legs = solver.leg_lengths(pose);
  if (const auto bad = first_non_finite("L", legs)) {
    return non_finite_failure(err, "ik", *bad);
  }
  if (const auto violation = describe_leg_limit_violations(legs, solver.params().limits)) {
    return numerical_failure(err, "ik", "pose outside the leg limits: " + *violation);
  }
  print(out, Json{{"L", to_array(legs)}});
  return kExitOk;
}

int run_fk(const Solver& solver, const ref::Vec6& legs, const ref::Vec6& guess, std::ostream& out,
           std::ostream& err) {
  // Lengths outside the limits have no pose the machine can reach; say so before iterating.
  if (const auto violation = describe_leg_limit_violations(legs, solver.params().limits)) {
    return numerical_failure(err, "fk", "leg lengths outside the leg limits: " + *violation);
  }
  const ref::FkResult result =
      solver.forward_kinematics(legs, guess, kFkMaxIterations, kFkTolerance);
  if (result.singular) {
    return numerical_failure(err, "fk",
                             fmt::format("singular leg Jacobian after {} (residual {} m)",
                                         iterations_text(result.iterations), result.residual));
  }
  if (!std::isfinite(result.residual)) {
    return numerical_failure(err, "fk",
                             fmt::format("diverged: non-finite residual after {}",
                                         iterations_text(result.iterations)));
  }
  if (!result.converged) {
    return numerical_failure(
        err, "fk",
        fmt::format("not converged within {} (residual {} m, tolerance {} m)",
                    iterations_text(result.iterations), result.residual, kFkTolerance));
  }
  if (const auto bad = first_non_finite("q", result.pose)) {
    return non_finite_failure(err, "fk", *bad);
  }
  print(out, Json{{"pose", to_array(result.pose)},
                  {"iterations", result.iterations},
                  {"residual", result.residual}});
  return kExitOk;
}

int run_id(const Solver& solver, const ref::Vec9& q, const ref::Vec9& qd, const ref::Vec9& qdd,
           std::ostream& out, std::ostream& err) {
  if (const auto violation = pose_limit_violation(solver, q)) {
    return numerical_failure(err, "id", *violation);
  }
  const ref::Efforts efforts = solver.inverse_dynamics(q, qd, qdd);
  if (const auto bad = first_non_finite("F", efforts.F)) {
    return non_finite_failure(err, "id", *bad);
  }
  if (const auto bad = first_non_finite("M", efforts.M)) {
    return non_finite_failure(err, "id", *bad);
  }
  print(out, Json{{"F", to_array(efforts.F)}, {"M", to_array(efforts.M)}});
  return kExitOk;
}

int run_fd(const Solver& solver, const ref::Vec9& q, const ref::Vec9& qd, const ref::Vec6& F,
           const ref::Vec3& M, std::ostream& out, std::ostream& err) {
  if (const auto violation = pose_limit_violation(solver, q)) {
    return numerical_failure(err, "fd", *violation);
  }
  const ref::Vec9 qdd = solver.forward_dynamics(q, qd, F, M);
  if (const auto bad = first_non_finite("qdd", qdd)) {
    return non_finite_failure(err, "fd", *bad);
  }
  print(out, Json{{"qdd", to_array(qdd)}});
  return kExitOk;
}

}  // namespace flightsim::cli
