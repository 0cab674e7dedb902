// The flightsim command line: subcommands ik, fk, id, fd and simulate (INTERFACE.md).
#pragma once

#include <ostream>

namespace flightsim::cli {

/// Parses `argv` (argv[0] is the program name), runs the chosen subcommand and returns the
/// process exit status: kExitOk, kExitBadInput (bad usage, bad vector argument, bad parameter
/// file; also every CLI11 parse error), kExitNumericalFailure, or kExitInternalError for an
/// unexpected exception (a bug). Results go to `out` as one JSON object (or simulate's
/// summary), `--help` text to `out`, every message to `err`. Never throws.
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace flightsim::cli
