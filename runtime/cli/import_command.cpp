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
  CLI::App* command =
      app.add_subcommand("import", "Write a kinematics-only parameter file from a LinuxCNC genhexkins HAL file.");
  command->add_option("FORMAT", args.format, "The description's format; only 'genhexkins' (LinuxCNC) so far")
      ->check(CLI::IsMember({"genhexkins"}))
      ->required();
  command
      ->add_option("FILE", args.hal_file,
                   "HAL file with the setp lines of genhexkins.base.N.x/y/z and genhexkins.platform.N.x/y/z")
      ->required();
  command->add_option("--scale", args.scale, "Metres per unit of the HAL file (0.001 for mm, 0.0254 for inches)")
      ->type_name("S")
      ->required();
  command
      ->add_option("--home-height", args.home_height,
                   "Home height, m: platform origin above base origin at home (genhexkins z = H/S)")
      ->type_name("H")
      ->required();
  command->add_option("--out", args.out_file, "Parameter file to write (atomically); default: stdout")
      ->type_name("FILE")
      ->check([](const std::string& value) { return value.empty() ? std::string("must not be empty") : std::string(); },
              "", "NonEmpty");
  command->footer(
      "Reads the 36 joint coordinates (lines 'setp NAME VALUE' or 'NAME = VALUE', N = 0..5; comments,\n"
      "other lines and the other genhexkins pins are ignored) and writes a kinematics-only parameter file:\n"
      "base_hinges = S * base.N, platform_hinges = S * platform.N, h = H, and when the file sets them\n"
      "base_hinge_axes = base-n.N, platform_hinge_axes = platform-n.N (the joint axes, all six or none);\n"
      "no platform, turntable or limits (add them by hand). A pose q1..q6 of the result is genhexkins' x = q1/S, y = "
      "q2/S,\n"
      "z = (q3 + H)/S with Rz(c) Ry(b) Rx(a) = Rx(q4) Ry(q5) Rz(q6) (README, \"Your own machine\").\n"
      "Exit 2 if a coordinate is missing, set twice or not a number (the pin and line are named), S or H\n"
      "is not a positive number, or the leg Jacobian is singular at home (the parameter file check).\n"
      "Example (LinuxCNC's default machine read as inches, home 20 in above the base):\n"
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
  params::parse_params(text, fmt::format("{} imported from {}",
                                         args.out_file.empty() ? "the parameter file" : args.out_file, args.hal_file));
  if (args.out_file.empty()) {
    out << text;
    return kExitOk;
  }
  write_file_atomically(args.out_file, [&text](std::ostream& file) { file << text; });
  err << "flightsim import genhexkins: wrote " << args.out_file << '\n';
  return kExitOk;
}

}  // namespace flightsim::cli
