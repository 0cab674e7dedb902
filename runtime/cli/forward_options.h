// flightsim simulate --dynamics forward: the closed-loop options (CLI11) and their strict parsing.
// Kept apart from command_line.h so that `simulate` gains the forward mode through one call.
#pragma once

#include <optional>
#include <string>

#include "runtime/motion/closed_loop.h"

namespace CLI {
class App;
}

namespace flightsim::cli {

/// The forward-mode options of `simulate`, unparsed; an empty string means "not given".
struct ForwardArgs {
  std::string dynamics = "inverse";  ///< "inverse" or "forward" (checked by CLI11)
  std::string substeps;              ///< RK4 steps per sample interval
  std::string kp;                    ///< 1/s²
  std::string kd;                    ///< 1/s
  std::string perturb;               ///< q1..q9 offsets of the initial state (m, rad)
};

/// Adds --dynamics, --substeps, --kp, --kd and --perturb to the `simulate` command, bound to `args`
/// (which must outlive parsing), and appends the control law to the command's help footer.
void add_forward_options(CLI::App& simulate, ForwardArgs& args);

/// nullopt for --dynamics inverse, where giving any forward-only option is an input error naming it.
/// For --dynamics forward the ClosedLoopOptions of the options given, defaults of closed_loop.h for
/// the others. Throws params::InputError naming the option when a value is not a (finite) number,
/// --substeps is not a whole number, or --perturb has not 9 elements. The values themselves (signs,
/// ranges, stability at the sample rate) are checked once, by check_closed_loop_options.
std::optional<ClosedLoopOptions> closed_loop_options(const ForwardArgs& args, int coordinates);

}  // namespace flightsim::cli
