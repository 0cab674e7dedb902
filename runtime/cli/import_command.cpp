// The `flightsim import genhexkins` command (see import_command.h).
#include "runtime/cli/import_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "params/params.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/vector_argument.h"
#include "runtime/import/genhexkins_convention.h"
#include "runtime/import/genhexkins_hal.h"
#include "runtime/io/output_file.h"

namespace flightsim::cli {

CLI::App* define_import(CLI::App& app, ImportArgs& args) {
  CLI::App* command = app.add_subcommand("import", "Write a parameter file from another program's machine description.");
  command->require_subcommand(1, 1);
  CLI::App* genhexkins = command->add_subcommand(
      "genhexkins", "From a LinuxCNC HAL file's genhexkins joint coordinates (kinematics only).");
  genhexkins->add_option("FILE", args.hal_file, "HAL file with the setp genhexkins.base.N.x/y/z and genhexkins.platform.N.x/y/z lines")
      ->required();
  genhexkins->add_option("--scale", args.scale, "Metres per unit of the HAL file (0.001 for mm, 0.0254 for inches)")
      ->type_name("S")
      ->required();
  genhexkins->add_option("--home-height", args.home_height,
                         "Home height H, m: the height of the platform origin above the base origin at the pose you "
                         "call home (genhexkins pose 0, 0, H/S, 0, 0, 0)")
      ->type_name("H")
      ->required();
  genhexkins->add_option("--out", args.out_file, "Parameter file to write; default: stdout")->type_name("FILE");
  genhexkins->footer(
      "Reads the 36 joint coordinates (setp NAME VALUE or NAME = VALUE; N = 0..5; comments, other lines and\n"
      "the other genhexkins pins are ignored) and writes a kinematics-only parameter file: base_hinges =\n"
      "S * base.N, platform_hinges = S * platform.N, h = H; no platform, turntable or leg limits (add them\n"
      "by hand). A pose q1..q6 of the result is genhexkins' x = q1/S, y = q2/S, z = (q3 + H)/S with\n"
      "Rz(c) Ry(b) Rx(a) = Rx(q4) Ry(q5) Rz(q6) (README, \"Your own machine\").\n"
      "Exit 2 if a coordinate is missing, set twice or not a number (the pin and line are named), S or H is\n"
      "not a positive number, or the leg Jacobian is singular at home (the parameter file check).\n"
      "Example (LinuxCNC's default machine in inches, home 20 in above the base):\n"
      "  flightsim import genhexkins hexapod.hal --scale 0.0254 --home-height 0.508 --out hexapod.json");
  return command;
}

int run_import(const ImportArgs& args, std::ostream& out, std::ostream& err) {
  const double scale = parse_positive_number(args.scale, "--scale");
  const double home_height = parse_positive_number(args.home_height, "--home-height");
  const import::GenhexkinsJoints joints = import::load_genhexkins_hal_file(args.hal_file);
  const params::Params machine = import::genhexkins_machine(joints, scale, home_height);
  const std::string text = params::to_json_text(machine);
  // The parser's checks (regular leg Jacobian at home, ...) are the contract of a parameter file.
  params::parse_params(text, fmt::format("{} imported from {}", args.out_file.empty() ? "the parameter file" : args.out_file,
                                         args.hal_file));
  if (args.out_file.empty()) {
    out << text;
    return kExitOk;
  }
  write_file_atomically(args.out_file, [&text](std::ostream& file) { file << text; });
  err << "flightsim import genhexkins: wrote " << args.out_file << '\n';
  return kExitOk;
}

}  // namespace flightsim::cli
