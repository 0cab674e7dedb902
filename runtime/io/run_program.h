// IO - running an external program (gnuplot) in a given directory and capturing its output.
#pragma once

#include <string>
#include <vector>

namespace flightsim {

/// What happened to one program run.
struct ProgramResult {
  bool started = false;  ///< false: the program could not be executed (not found, not executable)
  int exit_code = -1;    ///< exit status when it exited normally; -1 when killed by a signal or not started
  std::string output;    ///< its stdout and stderr, interleaved; or why it could not start
};

/// Runs `program` (looked up on PATH when it has no '/') with `arguments`, working directory
/// `working_dir`, stdin from /dev/null. Blocks until it ends. Never throws for a failing program:
/// the outcome is the result value.
ProgramResult run_program(const std::string& program, const std::vector<std::string>& arguments,
                          const std::string& working_dir);

}  // namespace flightsim
