// The `flightsim import genhexkins` command: a LinuxCNC genhexkins HAL file to a parameter file.
#pragma once

#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace flightsim::cli {

/// `import genhexkins FILE --scale S --home-height H [--out FILE]`, unparsed; an empty out_file means
/// stdout.
struct ImportArgs {
  std::string format;  ///< "genhexkins" (checked by CLI11)
  std::string hal_file;
  std::string scale;
  std::string home_height;
  std::string out_file;
};

/// Adds `import FORMAT FILE` to `app`, options bound to `args`; returns the command, owned by `app`.
CLI::App* define_import(CLI::App& app, ImportArgs& args);

/// Reads the HAL file, builds the kinematics-only parameter file, validates it as the parser does
/// and writes it to --out (atomically) or stdout. Throws params::InputError naming the culprit.
int run_import(const ImportArgs& args, std::ostream& out, std::ostream& err);

}  // namespace flightsim::cli
