// flightsim command line: parse, run the chosen command of the command table, map errors to exit codes.
#include "runtime/cli/app.h"

#include <exception>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "params/params.h"
#include "runtime/cli/command_line.h"
#include "runtime/cli/command_table.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/usage_hints.h"

namespace flightsim::cli {
namespace {

int run_parsed(const std::vector<std::pair<const CLI::App*, const CommandEntry*>>& commands, const Arguments& args,
               std::ostream& out, std::ostream& err) {
  std::string names;
  for (const auto& [command, entry] : commands) {
    if (command->parsed()) return entry->run(args, out, err);
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  // The list comes from the command table, so a new command is named here without another edit.
  err << "flightsim: error: a command is required (one of " << names << ")\n"
      << "Run 'flightsim --help' for usage.\n";
  return kExitBadInput;
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    CLI::App app{"", "flightsim"};
    define_command_line(app);
    Arguments args;
    std::vector<std::pair<const CLI::App*, const CommandEntry*>> commands;
    for (const CommandEntry& entry : command_table()) commands.emplace_back(entry.define(app, args), &entry);
    std::vector<std::string> names;
    for (const auto& command : commands) names.push_back(command.first->get_name());
    // Mistakes CLI11 would only call "not expected": say what was meant instead.
    const std::span<const char* const> words(argv, static_cast<std::size_t>(argc));
    std::optional<std::string> hint = unknown_command_message(words, names);
    if (!hint) hint = split_vector_message(words);
    if (hint) {
      err << "flightsim: error: " << *hint << "\nRun 'flightsim --help' for usage.\n";
      return kExitBadInput;
    }
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
      // CLI11 has its own exit codes (106 for a missing option, ...); INTERFACE.md has 2.
      return app.exit(error, out, err) == 0 ? kExitOk : kExitBadInput;
    }
    return run_parsed(commands, args, out, err);
  } catch (const params::InputError& error) {
    err << "flightsim: error: " << error.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& error) {
    err << "flightsim: internal error (this is a bug in flightsim): " << error.what() << '\n';
    return kExitInternalError;
  } catch (...) {
    err << "flightsim: internal error (this is a bug in flightsim): unknown exception\n";
    return kExitInternalError;
  }
}

}  // namespace flightsim::cli
