// The `flightsim workspace` command (see workspace_command.h).
#include "runtime/cli/workspace_command.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "params/params.h"
#include "runtime/cli/command_line.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/progress_bar.h"
#include "runtime/cli/vector_argument.h"
#include "runtime/io/output_file.h"
#include "runtime/output/figures.h"
#include "runtime/output/workspace_figures.h"
#include "runtime/output/workspace_json.h"
#include "runtime/output/workspace_report.h"
#include "runtime/workspace/datasheet.h"

namespace flightsim::cli {
namespace {

// Beyond this many points per axis the scan's memory (about 80 bytes per grid point) passes 0.3 GB.
constexpr int kMaxResolution = 161;

int parse_resolution(const std::string& text) {
  if (text.empty()) return workspace::kDefaultResolution;
  const double value = parse_number(text, "--resolution");
  if (value != std::floor(value) || value < workspace::kMinResolution || value > kMaxResolution)
    throw params::InputError(
        fmt::format("--resolution: expected a whole number of grid points per axis from {} to {}, got {}",
                    workspace::kMinResolution, kMaxResolution, text));
  return static_cast<int>(value);
}

params::Params load_machine(const std::string& config) {
  params::Params machine = config.empty() ? params::default_params() : params::load_params_file(config);
  if (!machine.limits)
    throw params::InputError(fmt::format(
        "{}: no \"limits\": the workspace is where every stated limit holds, and it needs at least leg_min and "
        "leg_max (m)",
        config.empty() ? "built-in defaults" : config));
  return machine;
}

}  // namespace

CLI::App* define_workspace(CLI::App& app, WorkspaceArgs& args) {
  CLI::App* command = app.add_subcommand(
      "workspace", "The workspace datasheet: excursions from home, workspace volumes, conditioning, figures.");
  add_config_option(*command, args.config);
  command->add_option("--out", args.out_dir, "Directory for workspace.json, report.md and the figures")
      ->type_name("DIR")
      ->capture_default_str();
  command->add_option("--attitude", args.attitude, "q4,q5,q6 (rad) of the constant-orientation workspace")
      ->type_name("q4,q5,q6")
      ->capture_default_str();
  command->add_option("--position", args.position, "q1,q2,q3 (m) of the constant-position orientation workspace")
      ->type_name("q1,q2,q3")
      ->capture_default_str();
  command
      ->add_option("--resolution", args.resolution,
                   fmt::format("Grid points per axis of each workspace's box, {}..{} (default {}); the run time "
                               "grows as its cube",
                               workspace::kMinResolution, kMaxResolution, workspace::kDefaultResolution))
      ->type_name("R");
  command->add_flag("--progress", args.progress, "Draw the progress bar on stderr even when it is not a terminal");
  command->add_flag("--no-plots", args.no_plots, "Write workspace.json and report.md only: no figures");
  command->footer(
      "Every limit the parameter file states takes part (leg_min/leg_max, joint angles, leg clearance,\n"
      "max_condition; docs/parameters.md). Excursions: each of q1..q6 alone from home, both ways, to\n"
      "1e-5 m / 1e-5 rad, with the limit that stops it. Constant-orientation workspace: the positions\n"
      "q1..q3 at --attitude connected to position 0 where every limit holds, volume in m^3; orientation\n"
      "workspace: q4..q6 at --position connected to attitude 0, in rad^3. Each is a grid of R points per\n"
      "axis over a box widened until the region no longer touches it (positions up to the machine's reach,\n"
      "angles up to +-pi); the volume counts the region's grid points times the cell volume, and its error\n"
      "bound counts every boundary cell. Also: the worst homogeneous condition number in each and where,\n"
      "and the poses evaluated per second. Writes DIR/workspace.json, DIR/report.md (printed) and\n"
      "translation_slices.png, orientation_slice.png, excursions.png (gnuplot; scripts kept).\n"
      "Exit 2 for bad input (also a parameter file without leg limits); exit 3 if home or a seed pose\n"
      "(position 0 at --attitude, --position at attitude 0) violates a limit, which is named.\n"
      "Example (the workspace tilted 0.1 rad in pitch):\n"
      "  flightsim workspace --attitude 0,0.1,0 --out tilted");
  return command;
}

int run_workspace(const WorkspaceArgs& args, std::ostream& out, std::ostream& err) {
  workspace::DatasheetRequest request;
  request.attitude = parse_vector(args.attitude, "--attitude", 3);
  request.position = parse_vector(args.position, "--position", 3);
  request.resolution = parse_resolution(args.resolution);
  const workspace::PoseEvaluator evaluator(load_machine(args.config));
  const DatasheetLabels labels{args.config.empty() ? "built-in defaults" : args.config};

  const std::array<std::pair<params::Vec6, std::string>, 3> seeds{{
      {params::Vec6::Zero(), "home"},
      {request.translation_seed(), "position 0 at --attitude"},
      {request.orientation_seed(), "--position at attitude 0"},
  }};
  for (const auto& [pose, what] : seeds) {
    if (const auto violation = workspace::seed_violation(evaluator, pose, what)) {
      err << "flightsim workspace: numerical failure: " << *violation << "; there is no workspace around it\n";
      return kExitNumericalFailure;
    }
  }

  const std::filesystem::path dir(args.out_dir);
  ensure_output_directory(dir);
  std::optional<ProgressBar> bar;
  if (args.progress || is_terminal(err)) bar.emplace(err);
  const workspace::Datasheet sheet =
      compute_datasheet(evaluator, request,
                        bar ? workspace::StageProgress([&bar](std::string_view stage, std::size_t done,
                                                              std::size_t total) { bar->update(stage, done, total); })
                            : workspace::StageProgress());
  bar.reset();

  const std::string report = workspace_report(sheet, request, labels);
  write_file_atomically(dir / "workspace.json",
                        [&](std::ostream& file) { file << workspace_json(sheet, request, labels); });
  write_file_atomically(dir / "report.md", [&report](std::ostream& file) { file << report; });
  out << report;
  if (!args.no_plots) make_workspace_figures(sheet, evaluator.limits(), dir, labels, gnuplot_program(), err);
  err << "flightsim workspace: wrote " << (dir / "workspace.json").string() << " and report.md\n";
  return kExitOk;
}

}  // namespace flightsim::cli
