// The flightsim command line's definition: subcommands, options, help texts (CLI11).
// Options are bound to plain strings here; app.cpp parses and validates their values, so that
// every bad value gets the same strict checks and messages (vector_argument.h).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace flightsim::cli {

/// Options every command takes: `--config FILE` (empty: built-in defaults) and `--engine`.
struct CommonArgs {
  std::string config;
  std::string engine = "generated";  ///< "generated" or "reference" (checked by CLI11)
};

/// `ik --pose`: six comma-separated numbers (m, m, m, rad, rad, rad), unparsed.
struct IkArgs {
  CommonArgs common;
  std::string pose;
};

/// `fk --legs [--guess]`: leg lengths (m) and the starting pose, unparsed.
struct FkArgs {
  CommonArgs common;
  std::string legs;
  std::string guess = "0,0,0,0,0,0";
};

/// `id --q --qd --qdd`: nine numbers each, unparsed.
struct IdArgs {
  CommonArgs common;
  std::string q;
  std::string qd;
  std::string qdd;
};

/// `fd --q --qd --F --M`: 9, 9, 6 (N) and 3 (N·m) numbers, unparsed.
struct FdArgs {
  CommonArgs common;
  std::string q;
  std::string qd;
  std::string forces;
  std::string torques;
};

/// `simulate`: an empty trajectory or duration means "not given".
struct SimulateArgs {
  CommonArgs common;
  std::string scenario = "paper";
  std::string trajectory;
  std::string duration;  ///< s
  std::string rate = "100";  ///< Hz
  std::string out_dir = "out";
  bool no_plots = false;
};

/// The values of all commands; only the chosen command's fields are filled by parsing.
struct Arguments {
  IkArgs ik;
  FkArgs fk;
  IdArgs id;
  FdArgs fd;
  SimulateArgs simulate;
};

/// The subcommands, owned by the CLI::App they were added to; `parsed()` tells which one ran.
struct Commands {
  CLI::App* ik = nullptr;
  CLI::App* fk = nullptr;
  CLI::App* id = nullptr;
  CLI::App* fd = nullptr;
  CLI::App* simulate = nullptr;
};

/// Sets up `app` as the flightsim command line: description and footer (units, exit statuses),
/// at most one subcommand, CLI11 errors prefixed "flightsim: error:", and the five subcommands
/// with their options bound to `args`. `args` must outlive parsing with `app`.
Commands define_command_line(CLI::App& app, Arguments& args);

}  // namespace flightsim::cli
