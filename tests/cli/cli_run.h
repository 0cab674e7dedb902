// Tests - one flightsim command line run in process through run_cli, its exit status and both streams.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "runtime/cli/app.h"

namespace flightsim::test {

struct CliRun {
  int exit_status = -1;
  std::string out;
  std::string err;
};

/// Runs `flightsim arguments...` (argv[0] is "flightsim").
inline CliRun run_flightsim(const std::vector<std::string>& arguments) {
  std::vector<const char*> argv{"flightsim"};
  for (const std::string& argument : arguments) argv.push_back(argument.c_str());
  std::ostringstream out, err;
  const int status = cli::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

}  // namespace flightsim::test
