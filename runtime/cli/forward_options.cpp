// flightsim simulate --dynamics forward: option definitions, help text and value parsing.
#include "runtime/cli/forward_options.h"

#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "params/params.h"
#include "runtime/cli/vector_argument.h"

namespace flightsim::cli {
namespace {

constexpr const char* kForwardFooter =
    "\n--dynamics forward integrates M(q) q'' + h(q, q') = (J_Lᵀ F; M1, M2, M3) with fixed-step\n"
    "RK4 (--substeps steps per sample) under a computed-torque controller that tracks the motion:\n"
    "  q''* = q''_ref + Kd (q'_ref - q') + Kp (q_ref - q),  (F, M) = inverse dynamics at (q, q', q''*),\n"
    "so the error e = q_ref - q obeys e'' + Kd e' + Kp e = 0 (defaults Kp = 100 1/s², Kd = 20 1/s:\n"
    "critically damped, 10 rad/s). The run starts at q_ref(0) + --perturb with q'(0) = q'_ref(0).\n"
    "trajectory.csv then holds the simulated q, qd, qdd, the applied F and M, and e1..e9 after M3;\n"
    "the figures add tracking_error.png and the report the largest and final |e| per coordinate.\n"
    "Example (start 1 cm and 0.05 rad off the paper's scenario):\n"
    "  flightsim simulate --dynamics forward --duration 10 --perturb 0.01,0,0,0,0,0,0.05,0,0";

double parse_gain(const std::string& text, const char* flag, double fallback) {
  return text.empty() ? fallback : parse_number(text, flag);
}

// Parsing only: the range 1..kMaxSubsteps is check_closed_loop_options' to decide.
int parse_substeps(const std::string& text) {
  if (text.empty()) return kDefaultSubsteps;
  const double value = parse_number(text, "--substeps");
  if (value != std::floor(value) || std::abs(value) > std::numeric_limits<int>::max())
    throw params::InputError(fmt::format("--substeps: must be a whole number, got '{}'", text));
  return static_cast<int>(value);
}

}  // namespace

void add_forward_options(CLI::App& simulate, ForwardArgs& args) {
  simulate
      .add_option("--dynamics", args.dynamics,
                  "'inverse': sample the motion through inverse dynamics; 'forward': simulate it, integrating "
                  "the forward dynamics under a tracking controller (see below)")
      ->check(CLI::IsMember({"inverse", "forward"}))
      ->type_name("MODE")
      ->capture_default_str();
  simulate
      .add_option("--substeps", args.substeps,
                  fmt::format("Forward only: RK4 steps per sample interval (default {})", kDefaultSubsteps))
      ->type_name("N");
  simulate
      .add_option("--kp", args.kp, fmt::format("Forward only: position gain Kp, 1/s² (>= 0; default {})", kDefaultKp))
      ->type_name("KP");
  simulate.add_option("--kd", args.kd, fmt::format("Forward only: rate gain Kd, 1/s (>= 0; default {})", kDefaultKd))
      ->type_name("KD");
  simulate
      .add_option("--perturb", args.perturb,
                  "Forward only: offsets added to the initial q1..q9 (m, rad; default zeros)")
      ->type_name("q1,..,q9");
  simulate.footer(simulate.get_footer() + kForwardFooter);
}

std::optional<ClosedLoopOptions> closed_loop_options(const ForwardArgs& args, int coordinates) {
  if (args.dynamics != "forward") {
    const std::array<std::pair<const char*, const std::string*>, 4> forward_only{
        {{"--substeps", &args.substeps}, {"--kp", &args.kp}, {"--kd", &args.kd}, {"--perturb", &args.perturb}}};
    for (const auto& [flag, value] : forward_only)
      if (!value->empty()) throw params::InputError(fmt::format("{}: applies only to --dynamics forward", flag));
    return std::nullopt;
  }
  ClosedLoopOptions options;
  options.gains.kp = parse_gain(args.kp, "--kp", kDefaultKp);
  options.gains.kd = parse_gain(args.kd, "--kd", kDefaultKd);
  options.substeps = parse_substeps(args.substeps);
  if (!args.perturb.empty())
    options.perturbation = parse_machine_vector(args.perturb, "--perturb", coordinates,
                                                "one per coordinate q1..q" + std::to_string(coordinates));
  return options;
}

}  // namespace flightsim::cli
