// Fuzz - one entry point per fuzzed parser of user input, shared by the libFuzzer targets and the
// corpus replay test: arbitrary bytes in, and either a valid result or params::InputError out.
#pragma once

#include <stdexcept>
#include <string_view>

namespace flightsim::fuzz {

/// A broken promise of a parser: an exception other than params::InputError escaped it, an InputError
/// message did not name its source or argument, or an accepted input violated the postconditions.
/// Uncaught in a libFuzzer target, it aborts and the fuzzer saves the input as a crash.
class ContractViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// What a parser made of one input.
enum class Outcome { kAccepted, kRejected };

/// Source names the fuzz entry points pass; every InputError message must start with them.
inline constexpr std::string_view kParamsSource = "fuzz.json";
inline constexpr std::string_view kVectorArgument = "--fuzz";
inline constexpr std::string_view kTrajectorySource = "fuzz.csv";

/// params::parse_params on `data`. When accepted: to_json_text of the result parses back to an equal
/// Params (params.h's round-trip promise). Throws ContractViolation on any broken promise.
Outcome fuzz_params(std::string_view data);

/// The CLI's numeric parsers. The first byte chooses the parser and the expected count (1..12) of
/// parse_vector; the rest is the argument text. When accepted: the right count of finite numbers that
/// print and parse back bit-identically, and > 0 for parse_positive_number.
Outcome fuzz_vector(std::string_view data);

/// parse_trajectory_csv on `data`. When accepted: >= kMinTrajectoryRows rows, nine columns of the same
/// length, finite values, strictly increasing t; the spline motion built from it evaluates at its
/// start, middle and end without throwing.
Outcome fuzz_trajectory(std::string_view data);

}  // namespace flightsim::fuzz
