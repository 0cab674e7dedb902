// Fuzz - replays the committed seed corpora and the saved fuzzer findings through the fuzz entry
// points with the project's own compiler, so every CI run re-checks them without libFuzzer.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "tests/fuzz/fuzz_inputs.h"

namespace {

namespace fs = std::filesystem;
using flightsim::fuzz::Outcome;

const fs::path kFuzzDir = FLIGHTSIM_FUZZ_DIR;

std::string read_bytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  REQUIRE(file.good());
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

/// Every file under corpus/<parser> and regressions/<parser> (sorted, so failures read the same).
std::set<fs::path> inputs_of(const std::string& parser) {
  std::set<fs::path> files;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = kFuzzDir / kind / parser;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) files.insert(entry.path());
  }
  return files;
}

/// Runs every input through `entry`; no ContractViolation (or any other exception) may escape, and
/// the corpus must hold both accepted and rejected inputs, so both paths of the harness are exercised.
template <typename Entry>
void check_replay(const std::string& parser, Entry entry) {
  const std::set<fs::path> files = inputs_of(parser);
  REQUIRE(!files.empty());
  int accepted = 0, rejected = 0;
  for (const fs::path& file : files) {
    INFO("input file " << file.string());
    Outcome outcome = Outcome::kRejected;
    CHECK_NOTHROW(outcome = entry(read_bytes(file)));
    ++(outcome == Outcome::kAccepted ? accepted : rejected);
  }
  INFO(parser << ": " << accepted << " accepted, " << rejected << " rejected");
  CHECK(accepted > 0);
  CHECK(rejected > 0);
}

}  // namespace

TEST_CASE("Every parameter-file corpus input is parsed or rejected with InputError", "[fuzz]") {
  check_replay("params", flightsim::fuzz::fuzz_params);
}

TEST_CASE("Every numeric-argument corpus input is parsed or rejected with InputError", "[fuzz]") {
  check_replay("vector", flightsim::fuzz::fuzz_vector);
}

TEST_CASE("Every trajectory corpus input is parsed or rejected with InputError", "[fuzz]") {
  check_replay("trajectory", flightsim::fuzz::fuzz_trajectory);
}
