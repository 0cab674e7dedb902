// Strict parsing of the CLI's numeric arguments: comma-separated vectors and single numbers.
// Kept free of CLI11 so that a fuzzer or a unit test can drive it directly.
#pragma once

#include <string_view>

#include <Eigen/Core>

namespace flightsim::cli {

/// Parses `text` as exactly `expected_count` comma-separated finite numbers.
///
/// Each element is one decimal floating-point literal (as std::from_chars accepts, with an
/// optional leading '+'), optionally surrounded by spaces or tabs; nothing else may follow it.
/// Precondition: expected_count >= 1.
/// Postcondition: the result has expected_count elements, all finite, each the correctly
/// rounded double of its token.
/// Throws params::InputError whose message names `argument_name` and, as applicable, the
/// expected and actual element counts, or the 1-based position and text of the first bad
/// token (empty, not a number, out of the range of double, or not finite).
Eigen::VectorXd parse_vector(std::string_view text, std::string_view argument_name, int expected_count);

/// parse_vector for an argument whose size comes from the machine: a wrong count says where the
/// expected count comes from, `reason` (e.g. "6 + 2 rings of rig.json"):
/// "--q: expected 8 values (6 + 2 rings of rig.json), got 9".
Eigen::VectorXd parse_machine_vector(std::string_view text, std::string_view argument_name, int expected_count,
                                     std::string_view reason);

/// Parses `text` as one finite number under the same rules as parse_vector.
/// Throws params::InputError naming `argument_name` and the token on failure.
double parse_number(std::string_view text, std::string_view argument_name);

/// Parses `text` as one finite number > 0 (for durations in s, rates in Hz, lengths in m).
/// Throws params::InputError naming `argument_name` when the value is not a number, is not
/// finite, or is <= 0.
double parse_positive_number(std::string_view text, std::string_view argument_name);

}  // namespace flightsim::cli
