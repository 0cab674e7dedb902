// Tests - the message of the params::InputError a call throws, for matching with CHECK_THAT.
#pragma once

#include <string>

#include "params/params.h"

namespace flightsim::test {

/// what() of the params::InputError that `call` throws, or a marker text when it throws none.
template <typename Call>
std::string input_error_message(Call&& call) {
  try {
    call();
  } catch (const params::InputError& error) {
    return error.what();
  }
  return "<no params::InputError thrown>";
}

}  // namespace flightsim::test
