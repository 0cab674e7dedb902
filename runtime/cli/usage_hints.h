// Plain-language messages for two command-line mistakes that CLI11 reports as riddles ("The following
// arguments were not expected: ..."): a misspelt command, and a vector the shell split at its spaces.
// Both are checked before CLI11 parses, and only fire on command lines CLI11 would reject anyway.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace flightsim::cli {

/// For `flightsim ikk ...`: "unknown command 'ikk'; did you mean 'ik'?" (the nearest command by edit
/// distance, if it is close), or the list of commands. nullopt when args[1] is a command or an option.
std::optional<std::string> unknown_command_message(std::span<const char* const> args,
                                                   const std::vector<std::string>& commands);

/// For `--pose 0, 0, 0.05, 0, 0.1, 0`: names the option and shows the vector written as one argument.
/// nullopt when no option is followed by more than one bare number-like argument.
std::optional<std::string> split_vector_message(std::span<const char* const> args);

}  // namespace flightsim::cli
