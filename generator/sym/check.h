// flightsim::sym - error types and the internal-invariant check that stays on in Release builds.
#pragma once

#include <stdexcept>
#include <string>

namespace flightsim::sym {

/// A user-caused error in building or transforming expressions (division by a constant zero, an
/// unbound symbol, mixing graphs). The message names the culprit.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A broken internal invariant: always a bug in flightsim-codegen, never the user's fault.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void fail_check(const char* condition, const std::string& message, const char* file, int line);

}  // namespace flightsim::sym

/// Checks an internal invariant in every build type (assert vanishes in Release, our build type).
#define FLIGHTSIM_CHECK(condition, message)                                                    \
  do {                                                                                         \
    if (!(condition)) ::flightsim::sym::fail_check(#condition, (message), __FILE__, __LINE__); \
  } while (false)
