// Unit tests of the CLI's leg-length limit check (runtime/cli/leg_limit_check.h).
#include "runtime/cli/leg_limit_check.h"

#include <initializer_list>
#include <string>

#include <catch2/catch.hpp>

namespace {

using flightsim::cli::describe_leg_limit_violations;
using flightsim::params::LegLimits;
using flightsim::params::Vec6;

const LegLimits kLimits{0.9, 1.4};  // INTERFACE.md's example file, m

// The check must report exactly the legs in `expected_fragments` (all of them, nothing for none).
void check_violations(const Vec6& legs, std::initializer_list<std::string> expected_fragments) {
  const auto message = describe_leg_limit_violations(legs, kLimits);
  CAPTURE(legs.transpose(), message.value_or("(none)"));
  REQUIRE(message.has_value() == (expected_fragments.size() > 0));
  for (const std::string& fragment : expected_fragments) {
    CAPTURE(fragment);
    CHECK(message->find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("legs inside the closed limit interval pass, including both ends", "[cli]") {
  check_violations((Vec6() << 0.9, 1.4, 1.0, 1.1427, 1.2, 1.3999).finished(), {});
}

TEST_CASE("no limits in the parameters means no violation however long a leg", "[cli]") {
  const Vec6 legs = Vec6::Constant(50.0);
  CHECK_FALSE(describe_leg_limit_violations(legs, std::nullopt).has_value());
}

TEST_CASE("every leg outside the limits is named with its length and the limit", "[cli]") {
  check_violations((Vec6() << 1.0, 1.5, 1.0, 0.5, 1.0, 1.0).finished(),
                   {"leg 2 length 1.5 m > leg_max 1.4 m", "leg 4 length 0.5 m < leg_min 0.9 m"});
  const auto message = describe_leg_limit_violations((Vec6() << 1.0, 1.5, 1.0, 0.5, 1.0, 1.0).finished(), kLimits);
  REQUIRE(message.has_value());
  CHECK(message->find("leg 1 ") == std::string::npos);
}

TEST_CASE("lengths just beyond a limit are shown at full precision", "[cli]") {
  check_violations((Vec6() << 1.4000000000000001, 1.0, 1.0, 1.0, 1.0, 1.0).finished(),
                   {"leg 1 length 1.4000000000000001 m > leg_max 1.4 m"});
}
