// Fuzz - the parser entry points of fuzz_inputs.h and the promises they check on every input.
#include "tests/fuzz/fuzz_inputs.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>

#include "params/params.h"
#include "runtime/cli/vector_argument.h"
#include "runtime/motion/trajectory_file.h"

namespace flightsim::fuzz {
namespace {

void require(bool promise_kept, const std::string& what) {
  if (!promise_kept) throw ContractViolation(what);
}

// Runs `parse`; InputError is the one allowed failure, and its message must name `prefix` first
// (common rules: the message names the file or argument and the reason).
template <typename Parse>
Outcome guarded(std::string_view prefix, Parse&& parse) {
  try {
    parse();
    return Outcome::kAccepted;
  } catch (const params::InputError& error) {
    const std::string_view message = error.what();
    require(
        message.starts_with(prefix) && message.size() > prefix.size() + 2,
        "InputError message does not start with '" + std::string(prefix) + "' and a reason: " + std::string(message));
    return Outcome::kRejected;
  } catch (const ContractViolation&) {
    throw;
  } catch (const std::exception& error) {
    throw ContractViolation(std::string("an exception other than InputError escaped: ") + error.what());
  } catch (...) {
    throw ContractViolation("a non-std exception escaped");
  }
}

std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void check_vector(const Eigen::VectorXd& values, int expected_count) {
  require(values.size() == expected_count, "parse_vector returned " + std::to_string(values.size()) +
                                               " elements, expected " + std::to_string(expected_count));
  std::string printed;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    require(std::isfinite(values(i)), "parse_vector accepted a non-finite element " + shortest(values(i)));
    if (i > 0) printed += ',';
    printed += shortest(values(i));
  }
  const Eigen::VectorXd again = cli::parse_vector(printed, kVectorArgument, expected_count);
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    require(same_bits(again(i), values(i)), "element " + std::to_string(i + 1) + " does not round-trip: " + printed);
  }
}

void check_table(const TrajectoryTable& table) {
  const std::size_t rows = table.t.size();
  require(rows >= kMinTrajectoryRows, "accepted a trajectory of " + std::to_string(rows) + " rows");
  for (std::size_t i = 0; i < rows; ++i) {
    require(std::isfinite(table.t[i]), "accepted a non-finite time in row " + std::to_string(i + 1));
    require(i == 0 || table.t[i] > table.t[i - 1], "accepted a non-increasing time in row " + std::to_string(i + 1));
  }
  for (const auto& column : table.q) {
    require(column.size() == rows, "a coordinate column differs in length from t");
    for (const double value : column) require(std::isfinite(value), "accepted a non-finite coordinate");
  }
}

}  // namespace

Outcome fuzz_params(std::string_view data) {
  return guarded(kParamsSource, [&] {
    const params::Params params = params::parse_params(data, kParamsSource);
    const std::string written = params::to_json_text(params);
    const params::Params again = params::parse_params(written, "to_json_text");
    require(again == params, "to_json_text does not round-trip; it wrote:\n" + written);
  });
}

Outcome fuzz_vector(std::string_view data) {
  if (data.empty()) return Outcome::kRejected;
  const auto selector = static_cast<unsigned char>(data.front());
  const std::string_view text = data.substr(1);
  const int expected_count = 1 + selector % 12;
  return guarded(kVectorArgument, [&] {
    switch (selector / 12 % 3) {
      case 0: check_vector(cli::parse_vector(text, kVectorArgument, expected_count), expected_count); break;
      case 1: {
        const double value = cli::parse_number(text, kVectorArgument);
        require(std::isfinite(value), "parse_number accepted " + shortest(value));
        break;
      }
      default: {
        const double value = cli::parse_positive_number(text, kVectorArgument);
        require(std::isfinite(value) && value > 0.0, "parse_positive_number accepted " + shortest(value));
      }
    }
  });
}

Outcome fuzz_trajectory(std::string_view data) {
  return guarded(kTrajectorySource, [&] {
    const TrajectoryTable table = parse_trajectory_csv(data, kTrajectorySource, 9);
    check_table(table);
    const Motion motion = trajectory_motion(table);
    for (const double fraction : {0.0, 0.5, 1.0})
      static_cast<void>(motion.evaluate(fraction * motion.default_duration));
  });
}

}  // namespace flightsim::fuzz
