// Strict parsing of comma-separated numeric CLI arguments (see vector_argument.h).
#include "runtime/cli/vector_argument.h"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "params/params.h"

namespace flightsim::cli {
namespace {

// Long tokens are cut in messages so a pasted file does not flood the terminal.
constexpr std::size_t kMaxQuotedTokenLength = 40;

std::string quoted(std::string_view token) {
  if (token.size() <= kMaxQuotedTokenLength) {
    return fmt::format("'{}'", token);
  }
  return fmt::format("'{}...'", token.substr(0, kMaxQuotedTokenLength));
}

std::string_view trim_blanks(std::string_view token) {
  const auto first = token.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = token.find_last_not_of(" \t");
  return token.substr(first, last - first + 1);
}

std::vector<std::string_view> split_on_commas(std::string_view text) {
  std::vector<std::string_view> tokens;
  if (trim_blanks(text).empty()) {
    return tokens;  // "" is zero elements, not one empty element
  }
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    if (comma == std::string_view::npos) {
      tokens.push_back(text.substr(start));
      return tokens;
    }
    tokens.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
}

// `where` describes the token's place, e.g. "element 3" or "value", for the message.
double parse_token(std::string_view raw, std::string_view argument_name, std::string_view where) {
  std::string_view token = trim_blanks(raw);
  if (token.empty()) {
    throw params::InputError(fmt::format("{}: {} is empty", argument_name, where));
  }
  // from_chars rejects a leading '+', which people do type; "+-1" must stay an error.
  std::string_view digits = token;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-' && digits[1] != '+') {
    digits.remove_prefix(1);
  }
  double value = 0.0;
  const char* const digits_end = digits.data() + digits.size();
  const auto [end, error] = std::from_chars(digits.data(), digits_end, value);
  // On out_of_range `end` still marks the matched literal, so "1e400x" is "not a number".
  if (end != digits_end || (error != std::errc{} && error != std::errc::result_out_of_range)) {
    throw params::InputError(fmt::format("{}: {} {} is not a number", argument_name, where, quoted(token)));
  }
  if (error == std::errc::result_out_of_range) {
    throw params::InputError(
        fmt::format("{}: {} {} is out of the range of a double", argument_name, where, quoted(token)));
  }
  if (!std::isfinite(value)) {
    throw params::InputError(
        fmt::format("{}: {} {} is not finite (inf and nan are not allowed)", argument_name, where, quoted(token)));
  }
  return value;
}

}  // namespace

Eigen::VectorXd parse_machine_vector(std::string_view text, std::string_view argument_name, int expected_count,
                                     std::string_view reason) {
  const auto count = static_cast<int>(split_on_commas(text).size());
  if (count != expected_count)
    throw params::InputError(fmt::format("{}: expected {} value{} ({}), got {}", argument_name, expected_count,
                                         expected_count == 1 ? "" : "s", reason, count));
  return parse_vector(text, argument_name, expected_count);
}

Eigen::VectorXd parse_vector(std::string_view text, std::string_view argument_name, int expected_count) {
  const std::vector<std::string_view> tokens = split_on_commas(text);
  const auto count = static_cast<int>(tokens.size());
  if (count != expected_count) {
    const bool has_empty = count > 0 && trim_blanks(tokens.back()).empty();
    throw params::InputError(fmt::format("{}: expected {} comma-separated number{}, got {}{}", argument_name,
                                         expected_count, expected_count == 1 ? "" : "s", count,
                                         has_empty ? " (the last one is empty)" : ""));
  }
  Eigen::VectorXd values(expected_count);
  for (int i = 0; i < count; ++i) {
    const std::string where = fmt::format("element {}", i + 1);
    values[i] = parse_token(tokens[static_cast<std::size_t>(i)], argument_name, where);
  }
  return values;
}

double parse_number(std::string_view text, std::string_view argument_name) {
  if (text.find(',') != std::string_view::npos) {
    throw params::InputError(fmt::format("{}: expected one number, got {}", argument_name, quoted(text)));
  }
  return parse_token(text, argument_name, "value");
}

double parse_positive_number(std::string_view text, std::string_view argument_name) {
  const double value = parse_number(text, argument_name);
  if (!(value > 0.0)) {
    throw params::InputError(fmt::format("{}: must be positive, got {}", argument_name, trim_blanks(text)));
  }
  return value;
}

}  // namespace flightsim::cli
