// The command-line mistakes that get a plain-language answer (runtime/cli/usage_hints.h), alone and
// through the whole CLI (run_cli): a misspelt command, a vector split at its spaces, a folder given
// as the parameter file.
#include "runtime/cli/usage_hints.h"

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "runtime/cli/app.h"
#include "runtime/cli/exit_codes.h"

namespace {

using flightsim::cli::split_vector_message;
using flightsim::cli::unknown_command_message;

const std::vector<std::string> kCommands{"ik", "fk", "id", "fd", "simulate"};

struct Result {
  int status;
  std::string out, err;
};

Result run(std::vector<const char*> args) {
  std::ostringstream out, err;
  const int status = flightsim::cli::run_cli(static_cast<int>(args.size()), args.data(), out, err);
  return {status, out.str(), err.str()};
}

}  // namespace

TEST_CASE("a misspelt command is named with the nearest command", "[cli][usage]") {
  const std::vector<const char*> ikk{"flightsim", "ikk", "--pose", "0,0,0,0,0,0"};
  CHECK(unknown_command_message(ikk, kCommands) == "unknown command 'ikk'; did you mean 'ik'?");
  const std::vector<const char*> simulat{"flightsim", "simulat"};
  CHECK(unknown_command_message(simulat, kCommands) == "unknown command 'simulat'; did you mean 'simulate'?");
  // Nothing close: the list instead of a wild guess.
  const std::vector<const char*> far{"flightsim", "workspace"};
  CHECK(unknown_command_message(far, kCommands) ==
        "unknown command 'workspace' (the commands are ik, fk, id, fd, simulate)");
  // Commands and options are not this mistake.
  const std::vector<const char*> ok{"flightsim", "ik", "--pose", "0,0,0,0,0,0"};
  CHECK_FALSE(unknown_command_message(ok, kCommands));
  const std::vector<const char*> option{"flightsim", "--help"};
  CHECK_FALSE(unknown_command_message(option, kCommands));
}

TEST_CASE("a vector split at its spaces is shown written as one argument", "[cli][usage]") {
  const std::vector<const char*> commas{"flightsim", "ik", "--pose", "0,", "0,", "0.05,", "0,", "0.1,", "0"};
  const auto message = split_vector_message(commas);
  REQUIRE(message);
  CHECK(message->find("--pose: the vector was split at its spaces into 6 arguments") == 0);
  CHECK(message->find("--pose 0,0,0.05,0,0.1,0 ") != std::string::npos);
  CHECK(message->find("--pose \"0, 0, 0.05, 0, 0.1, 0\"") != std::string::npos);
  // Spaces without commas, and negative numbers.
  const std::vector<const char*> spaces{"flightsim", "id", "--q", "-0.1", "0", "0", "--qd", "0,0,0,0,0,0,0,0,0"};
  const auto spaced = split_vector_message(spaces);
  REQUIRE(spaced);
  CHECK(spaced->find("--q -0.1,0,0 ") != std::string::npos);
  // Well-formed command lines are left to the parser.
  const std::vector<const char*> ok{"flightsim", "id", "--q", "0,0,0,0,0,0,0,0,0", "--qd", "0,0,0,0,0,0,0,0,0"};
  CHECK_FALSE(split_vector_message(ok));
  const std::vector<const char*> assigned{"flightsim", "ik", "--pose=-1,0,0,0,0,0"};
  CHECK_FALSE(split_vector_message(assigned));
}

TEST_CASE("the CLI answers the three usage mistakes with exit 2 and a message that says what to do", "[cli][usage]") {
  const Result ikk = run({"flightsim", "ikk", "--pose", "0,0,0,0,0,0"});
  CHECK(ikk.status == flightsim::cli::kExitBadInput);
  CHECK(ikk.out.empty());
  CHECK(ikk.err.find("flightsim: error: unknown command 'ikk'; did you mean 'ik'?") == 0);

  const Result split = run({"flightsim", "ik", "--pose", "0,", "0,", "0.05,", "0,", "0.1,", "0"});
  CHECK(split.status == flightsim::cli::kExitBadInput);
  CHECK(split.err.find("write it as one argument, without spaces: --pose 0,0,0.05,0,0.1,0") != std::string::npos);

  const std::string folder = std::filesystem::temp_directory_path().string();
  const Result directory = run({"flightsim", "ik", "--config", folder.c_str(), "--pose", "0,0,0,0,0,0"});
  CHECK(directory.status == flightsim::cli::kExitBadInput);
  CHECK(directory.err.find(folder + ": is a directory, not a parameter file") != std::string::npos);
}
