// Unit tests of the CLI's strict numeric argument parser (runtime/cli/vector_argument.h).
#include "runtime/cli/vector_argument.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <random>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "params/params.h"

namespace {

using flightsim::cli::parse_number;
using flightsim::cli::parse_positive_number;
using flightsim::cli::parse_vector;
using flightsim::params::InputError;

constexpr std::uint64_t kRoundTripSeed = 20240611;
constexpr int kRoundTripSamples = 20000;
constexpr std::uint64_t kGarbageSeed = 7;
constexpr int kGarbageSamples = 20000;

// Parsing must reject `text` with an InputError whose message contains every fragment.
void check_rejected(std::string_view text, int expected_count, std::initializer_list<std::string_view> fragments) {
  CAPTURE(text, expected_count);
  std::string message;
  try {
    const Eigen::VectorXd values = parse_vector(text, "--pose", expected_count);
    FAIL("accepted, parsed " << values.transpose());
  } catch (const InputError& error) {
    message = error.what();
  }
  CAPTURE(message);
  for (const std::string_view fragment : fragments) {
    CAPTURE(fragment);
    CHECK(message.find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("well-formed vectors parse to the exact doubles", "[cli]") {
  const Eigen::VectorXd values = parse_vector("0,-1.5,2e-3,+4,1E2,.25", "--pose", 6);
  REQUIRE(values.size() == 6);
  CHECK(values[0] == 0.0);
  CHECK(values[1] == -1.5);
  CHECK(values[2] == 2e-3);
  CHECK(values[3] == 4.0);
  CHECK(values[4] == 100.0);
  CHECK(values[5] == 0.25);
}

TEST_CASE("blanks around elements are allowed, so quoted lists with spaces work", "[cli]") {
  const Eigen::VectorXd values = parse_vector(" 1 ,\t2, 3 ", "--M", 3);
  CHECK(values == Eigen::Vector3d(1.0, 2.0, 3.0));
}

TEST_CASE("shortest round-trip text of random doubles parses back bit for bit", "[cli]") {
  std::mt19937_64 generator(kRoundTripSeed);
  for (int sample = 0; sample < kRoundTripSamples; ++sample) {
    // Random bit patterns cover subnormals, huge and tiny exponents and both signs.
    const double value = std::bit_cast<double>(generator());
    if (!std::isfinite(value)) {
      continue;
    }
    const std::string text = fmt::format("{},{}", value, -value);
    CAPTURE(kRoundTripSeed, sample, text);
    const Eigen::VectorXd parsed = parse_vector(text, "--q", 2);
    CHECK(std::bit_cast<std::uint64_t>(parsed[0]) == std::bit_cast<std::uint64_t>(value));
    CHECK(std::bit_cast<std::uint64_t>(parsed[1]) == std::bit_cast<std::uint64_t>(-value));
  }
}

TEST_CASE("a wrong element count names the argument, the expected and the actual count", "[cli]") {
  check_rejected("1,2,3", 6, {"--pose", "expected 6", "got 3"});
  check_rejected("1,2,3,4,5,6,7", 6, {"expected 6", "got 7"});
  check_rejected("", 6, {"expected 6", "got 0"});
  check_rejected("1,2,3,4,5,", 6, {"element 6", "empty"});
  check_rejected("1,2,3,4,5,6,", 6, {"got 7", "the last one is empty"});
}

TEST_CASE("a bad element names its 1-based position and its text", "[cli]") {
  check_rejected("0,0,abc,0,0,0", 6, {"--pose", "element 3", "'abc'", "not a number"});
  check_rejected("0,0,0,0,0,1.5x", 6, {"element 6", "'1.5x'", "not a number"});
  check_rejected("1,,2", 3, {"element 2", "empty"});
  check_rejected("1, ,2", 3, {"element 2", "empty"});
  for (const char* token : {"1 2", "0x10", "1e", "--1", "+-1", "++1", "-", "+", ".", "one", "1;"}) {
    check_rejected(fmt::format("{},0", token), 2, {"element 1", "not a number"});
  }
}

TEST_CASE("infinite, NaN and out-of-range elements are rejected", "[cli]") {
  check_rejected("inf,0", 2, {"element 1", "'inf'", "not finite"});
  check_rejected("0,-inf", 2, {"element 2", "'-inf'", "not finite"});
  check_rejected("0,nan", 2, {"element 2", "'nan'", "not finite"});
  check_rejected("0,Infinity", 2, {"element 2", "not finite"});
  check_rejected("1e400,0", 2, {"element 1", "'1e400'", "out of the range"});
  check_rejected("0,-1e-400", 2, {"element 2", "out of the range"});
  check_rejected("1e400x,0", 2, {"element 1", "not a number"});
}

TEST_CASE("a very long bad token is shortened in the message", "[cli]") {
  const std::string token(1000, '7');
  check_rejected(token + "z,0", 2, {"element 1", "...'", "not a number"});
}

TEST_CASE("single numbers parse strictly and positivity is enforced where asked", "[cli]") {
  CHECK(parse_number("-2.5", "--x") == -2.5);
  CHECK(parse_positive_number("100", "--rate") == 100.0);
  CHECK_THROWS_WITH(parse_number("1,2", "--x"), Catch::Contains("--x") && Catch::Contains("one number"));
  CHECK_THROWS_WITH(parse_number("abc", "--x"), Catch::Contains("'abc' is not a number"));
  CHECK_THROWS_WITH(parse_positive_number("-5", "--duration"), Catch::Contains("--duration: must be positive, got -5"));
  CHECK_THROWS_WITH(parse_positive_number("0", "--rate"), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(parse_positive_number("-0", "--rate"), Catch::Contains("must be positive"));
  CHECK_THROWS_WITH(parse_positive_number("inf", "--rate"), Catch::Contains("not finite"));
}

TEST_CASE("random byte strings either parse to finite values or throw InputError", "[cli]") {
  std::mt19937_64 generator(kGarbageSeed);
  // Mostly number-like characters, so that some samples parse and the error paths are all hit.
  constexpr std::string_view kAlphabet = "0123456789+-.,eEinfa x\t";
  std::uniform_int_distribution<std::size_t> pick(0, kAlphabet.size() - 1);
  std::uniform_int_distribution<int> length(0, 12);
  std::uniform_int_distribution<int> raw_byte(0, 255);
  int accepted = 0;
  for (int sample = 0; sample < kGarbageSamples; ++sample) {
    std::string text;
    const int size = length(generator);
    for (int i = 0; i < size; ++i) {
      const bool raw = raw_byte(generator) < 8;
      text += raw ? static_cast<char>(raw_byte(generator)) : kAlphabet[pick(generator)];
    }
    CAPTURE(kGarbageSeed, sample, text);
    try {
      const Eigen::VectorXd values = parse_vector(text, "--F", 2);
      REQUIRE(values.size() == 2);
      CHECK(values.allFinite());
      ++accepted;
    } catch (const InputError&) {
      // Rejection is the expected outcome for most samples; anything else escapes and fails.
    }
  }
  CHECK(accepted > 0);
}
