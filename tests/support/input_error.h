// Tests - the message of the ref::InputError a call throws, for matching with CHECK_THAT.
#pragma once

#include <string>

#include "runtime/params/params.h"

namespace flightsim::test {

/// what() of the ref::InputError that `call` throws, or a marker text when it throws none.
template <typename Call>
std::string input_error_message(Call&& call) {
  try {
    call();
  } catch (const ref::InputError& error) {
    return error.what();
  }
  return "<no ref::InputError thrown>";
}

}  // namespace flightsim::test
