// The flightsim command line's definition: subcommands, options, help texts (CLI11).
// Options are bound to plain strings here; the commands (command_table.cpp) parse their values, so that
// every bad value gets the same strict checks and messages (vector_argument.h).
#pragma once

#include <string>

#include "runtime/cli/forward_options.h"
#include "runtime/cli/import_command.h"
#include "runtime/cli/workspace_command.h"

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
  std::string duration;      ///< s
  std::string rate = "100";  ///< Hz
  std::string out_dir = "out";
  bool no_plots = false;
  ForwardArgs forward;  ///< --dynamics and the closed-loop options
};

/// `view [--pose] [--out]`: the pose (unparsed) and the page to write.
struct ViewArgs {
  CommonArgs common;
  std::string pose = "0,0,0,0,0,0";
  std::string out_file = "view.html";
};

/// The values of all commands; only the chosen command's fields are filled by parsing.
struct Arguments {
  IkArgs ik;
  FkArgs fk;
  IdArgs id;
  FdArgs fd;
  SimulateArgs simulate;
  ViewArgs view;
  ImportArgs import;
  WorkspaceArgs workspace;
};

/// Adds `--config FILE` (a parameter file; empty, when not given, means the built-in defaults).
void add_config_option(CLI::App& command, std::string& config);

/// Sets up `app` as the flightsim command line: description and footer (units, exit statuses), at most
/// one subcommand, CLI11 errors prefixed "flightsim: error:". The commands are added by command_table.h.
void define_command_line(CLI::App& app);

/// Each adds its subcommand to `app` with its options bound to `args` (which must outlive parsing) and
/// its help footer (units, exit statuses, an example); returns the subcommand, owned by `app`.
CLI::App* define_ik(CLI::App& app, IkArgs& args);
CLI::App* define_fk(CLI::App& app, FkArgs& args);
CLI::App* define_id(CLI::App& app, IdArgs& args);
CLI::App* define_fd(CLI::App& app, FdArgs& args);
CLI::App* define_simulate(CLI::App& app, SimulateArgs& args);
CLI::App* define_view(CLI::App& app, ViewArgs& args);

}  // namespace flightsim::cli
