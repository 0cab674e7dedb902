// The flightsim commands, registered in one table. A new command is one row of command_table.cpp: its
// options (a define_* of command_line.h) and the function that runs it once parsed.
#pragma once

#include <ostream>
#include <span>

#include "runtime/cli/command_line.h"

namespace CLI {
class App;
}

namespace flightsim::cli {

/// One command of the flightsim command line.
struct CommandEntry {
  /// Adds the subcommand to `app`, its options bound to the command's part of `args`; returns it.
  CLI::App* (*define)(CLI::App& app, Arguments& args);
  /// Parses and validates the command's option values, runs it and returns the process exit status
  /// (exit_codes.h). Throws params::InputError on a bad value, naming the option.
  int (*run)(const Arguments& args, std::ostream& out, std::ostream& err);
};

/// Every command, in the order `flightsim --help` lists them.
std::span<const CommandEntry> command_table();

}  // namespace flightsim::cli
