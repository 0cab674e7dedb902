// The `flightsim workspace` command: the machine's workspace datasheet (excursions, volumes,
// conditioning, figures) into a directory, the report also on stdout.
#pragma once

#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace flightsim::cli {

/// `workspace [--config F] [--out DIR] [--attitude q4,q5,q6] [--position q1,q2,q3] [--resolution R]
/// [--progress] [--no-plots]`, unparsed.
struct WorkspaceArgs {
  std::string config;  ///< empty: built-in defaults
  std::string out_dir = "workspace";
  std::string attitude = "0,0,0";  ///< rad
  std::string position = "0,0,0";  ///< m
  std::string resolution;          ///< empty: workspace::kDefaultResolution
  bool progress = false;
  bool no_plots = false;
};

/// Adds `workspace` to `app`, options bound to `args`; returns the command, owned by `app`.
CLI::App* define_workspace(CLI::App& app, WorkspaceArgs& args);

/// Computes the datasheet and writes DIR/workspace.json, DIR/report.md (printed on `out`) and the
/// figures. Throws params::InputError for bad input (naming it; also a file without leg limits);
/// returns kExitNumericalFailure, naming the limit, when home or a workspace's seed pose violates one.
int run_workspace(const WorkspaceArgs& args, std::ostream& out, std::ostream& err);

}  // namespace flightsim::cli
