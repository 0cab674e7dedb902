// The flightsim command line's definition: CLI11 subcommands, options and help texts.
#include "runtime/cli/command_line.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "runtime/cli/commands.h"

namespace flightsim::cli {
namespace {

constexpr const char* kAppDescription =
    "flightsim: kinematics, dynamics and simulation of the 9-DOF spinning flight simulator\n"
    "(a six-leg Stewart platform carrying a three-ring turntable; the model: docs/model.md).";

constexpr const char* kAppFooter = R"(Coordinates and units (SI throughout):
  q1,q2,q3   platform centre offset from its home position, m (base frame x, y, z)
  q4,q5,q6   platform attitude, rad: R = Rx(q4) Ry(q5) Rz(q6)
  q7,q8,q9   outer, middle and inner ring angles, rad
  rates in m/s and rad/s, accelerations in m/s² and rad/s²; leg lengths L in m;
  leg forces F in N (F > 0 pushes the platform away from the base); ring torques M in N·m.
Vectors are comma-separated numbers, e.g. --pose 0,0,0.05,0,0,0. A vector whose first
character is '-' followed by a digit works as is; otherwise write --pose=VALUE.
Results: one JSON object on stdout, numbers at full round-trip precision; messages on stderr.
Exit status: 0 success; 2 bad usage or bad input (arguments, parameter file);
  3 numerical failure: fk not converged or singular leg Jacobian (fk, id), a pose whose
  leg lengths lie outside the parameter file's "limits" (ik, fk, id and fd all check this),
  or a non-finite result; 1 internal error (a bug in flightsim).
Results near a singularity (id, fd) carry a "warnings" array and a warning on stderr.
Run 'flightsim COMMAND --help' for a command's options and an example.)";

// CLI11 would accept "--config ''" and the empty name would then mean "defaults": refuse it.
std::string require_non_empty(const std::string& value) { return value.empty() ? "must not be empty" : ""; }

void add_common_options(CLI::App& command, CommonArgs& args) {
  add_config_option(command, args.config);
  command
      .add_option("--engine", args.engine,
                  "Solver: 'generated' (symbolically generated code) or 'reference' "
                  "(hand-written numeric model)")
      ->check(CLI::IsMember({"generated", "reference"}))
      ->type_name("ENGINE")
      ->capture_default_str();
}

}  // namespace

void add_config_option(CLI::App& command, std::string& config) {
  command
      .add_option("--config", config, "Parameter file (JSON, keys in docs/parameters.md); default: built-in defaults")
      ->type_name("FILE")
      ->check(require_non_empty, "", "NonEmpty");
}

CLI::App* define_ik(CLI::App& app, IkArgs& args) {
  CLI::App* command =
      app.add_subcommand("ik", "Inverse kinematics: the six leg lengths L1..L6 (m) of a platform pose.");
  command->add_option("--pose", args.pose, "Platform pose q1,q2,q3 (m), q4,q5,q6 (rad)")
      ->type_name("q1,..,q6")
      ->required();
  add_common_options(*command, args.common);
  command->footer(
      "Prints {\"L\": [L1, ..., L6]} in m. Exit 3 if a length lies outside the leg limits.\n"
      "Example (platform raised 5 cm and pitched 0.1 rad):\n"
      "  flightsim ik --pose 0,0,0.05,0,0.1,0");
  return command;
}

CLI::App* define_fk(CLI::App& app, FkArgs& args) {
  CLI::App* command = app.add_subcommand("fk", "Forward kinematics: the machine's platform pose from six leg lengths.");
  command->add_option("--legs", args.legs, "Leg lengths L1..L6, m (each > 0)")->type_name("L1,..,L6")->required();
  command->add_option("--guess", args.guess, "Starting pose q1,q2,q3 (m), q4,q5,q6 (rad)")
      ->type_name("q1,..,q6")
      ->capture_default_str();
  add_common_options(*command, args.common);
  command->footer(
      fmt::format("Prints {{\"pose\": [q1, ..., q6], \"iterations\": n, \"residual\": r}}: pose in m and rad,\n"
                  "r = largest leg-length error in m; angles in (-pi, pi], |q5| <= pi/2. Newton steps follow\n"
                  "the straight path of leg lengths from those of the guess (default: home) to --legs.\n"
                  "Exit 3 if the legs lie outside the leg limits, the leg Jacobian is singular, the path\n"
                  "does not reach {} m within {} steps, or the pose reached is not in the machine's own\n"
                  "assembly mode (\"converged to another assembly mode (...)\", e.g. below the base plane).\n"
                  "Example (the home pose of the default parameters):\n"
                  "  flightsim fk --legs 1.1427,1.1427,1.1427,1.1427,1.1427,1.1427",
                  kFkTolerance, kFkMaxIterations));
  return command;
}

CLI::App* define_id(CLI::App& app, IdArgs& args) {
  CLI::App* command =
      app.add_subcommand("id", "Inverse dynamics: leg forces (N) and ring torques (N·m) for a motion state.");
  command->add_option("--q", args.q, "Coordinates q1..q(6+n) for n rings (m, m, m, then rad)")
      ->type_name("q1,..,q9")
      ->required();
  command->add_option("--qd", args.qd, "Rates q1'..q(6+n)' (m/s, then rad/s)")->type_name("6+n numbers")->required();
  command->add_option("--qdd", args.qdd, "Accelerations q1''..q(6+n)'' (m/s², then rad/s²)")
      ->type_name("6+n numbers")
      ->required();
  add_common_options(*command, args.common);
  command->footer(
      "Prints {\"F\": [F1, ..., F6], \"M\": [M1, ..., Mn]}: F in N (> 0 pushes the platform\n"
      "away from the base), M in N·m about each ring's joint axis, outermost first (\"M\": [] without\n"
      "rings). Near a leg singularity (leg Jacobian condition number > 1e3) or, with three rings, the\n"
      "gimbal singularity (|det W| < 1e-3, W the ring axes; |cos q8| for the default axes) the result gets a "
      "\"warnings\" array, also printed on stderr.\n"
      "Exit 3 if q1..q6 put a leg outside the leg limits, the leg Jacobian is numerically\n"
      "singular (condition number > 1/(6 eps)), or a result is not finite.\n"
      "Example (holding the home pose at rest):\n"
      "  flightsim id --q 0,0,0,0,0,0,0,0,0 --qd 0,0,0,0,0,0,0,0,0 --qdd 0,0,0,0,0,0,0,0,0");
  return command;
}

CLI::App* define_fd(CLI::App& app, FdArgs& args) {
  CLI::App* command = app.add_subcommand(
      "fd", "Forward dynamics: accelerations q1''..q(6+n)'' under given leg forces and ring torques.");
  command->add_option("--q", args.q, "Coordinates q1..q(6+n) for n rings (m, m, m, then rad)")
      ->type_name("q1,..,q9")
      ->required();
  command->add_option("--qd", args.qd, "Rates q1'..q(6+n)' (m/s, then rad/s)")->type_name("6+n numbers")->required();
  command->add_option("--F", args.forces, "Leg forces F1..F6, N (> 0 pushes the platform up)")
      ->type_name("F1,..,F6")
      ->required();
  command
      ->add_option("--M", args.torques,
                   "Ring torques M1..Mn, N·m, outermost ring first; required with rings, not allowed without")
      ->type_name("M1,M2,M3");
  add_common_options(*command, args.common);
  command->footer(
      "Prints {\"qdd\": [q1'', ..., q(6+n)'']} in m/s² and rad/s², with \"warnings\" near a\n"
      "singularity as for id (q'' stays well defined there: the mass matrix is positive definite).\n"
      "Exit 3 if q1..q6 put a leg outside the leg limits or a result is not finite.\n"
      "Example (the static leg forces of the default parameters at home):\n"
      "  flightsim fd --q 0,0,0,0,0,0,0,0,0 --qd 0,0,0,0,0,0,0,0,0 \\\n"
      "               --F 466.93,466.93,466.93,466.93,466.93,466.93 --M 0,0,0");
  return command;
}

CLI::App* define_simulate(CLI::App& app, SimulateArgs& args) {
  CLI::App* command =
      app.add_subcommand("simulate", "Run a motion through inverse dynamics; write the trajectory CSV and plots.");
  CLI::Option* scenario = command
                              ->add_option("--scenario", args.scenario,
                                           "Built-in motion: 'paper' (the paper's, 50 s) or 'spin' (360-degree ring "
                                           "turns, 60 s)")
                              ->check(CLI::IsMember({"paper", "spin"}))
                              ->type_name("NAME")
                              ->capture_default_str();
  CLI::Option* trajectory =
      command->add_option("--trajectory", args.trajectory,
                          "Motion from a CSV file instead: header t,q1,...,q9 (s, m, rad), at least 4 rows, "
                          "interpolated by cubic splines");
  trajectory->type_name("FILE")->check(require_non_empty, "", "NonEmpty");
  scenario->excludes(trajectory);
  command
      ->add_option("--duration", args.duration,
                   "Simulated time, s (> 0); default: the motion's own (paper 50, spin 60, a "
                   "file's time span)")
      ->type_name("S");
  command->add_option("--rate", args.rate, "Sample rate, Hz (> 0; duration * rate a whole number)")
      ->type_name("HZ")
      ->capture_default_str();
  command->add_option("--out", args.out_dir, "Output directory (created if missing)")
      ->type_name("DIR")
      ->check(require_non_empty, "", "NonEmpty")
      ->capture_default_str();
  command->add_flag("--no-plots", args.no_plots, "Write the CSV and the report only: no figures, no view.html");
  add_common_options(*command, args.common);
  command->footer(
      "Writes DIR/trajectory.csv (t, q, qd, qdd, L, Ld, F, M per sample, t from 0 to the\n"
      "duration inclusive), figures of leg forces, ring torques and leg lengths, and the 3-D replay\n"
      "view.html (opens offline in a browser); prints the extremes, limit violations and the\n"
      "closest approach to the gimbal singularity.\n"
      "Exit 3 if a leg leaves the leg limits (the files are still written, to show where).\n"
      "Example (the paper's scenario, 10 s at 200 Hz):\n"
      "  flightsim simulate --scenario paper --duration 10 --rate 200 --out out");
  add_forward_options(*command, args.forward);
  return command;
}

CLI::App* define_view(CLI::App& app, ViewArgs& args) {
  CLI::App* command =
      app.add_subcommand("view", "Write a 3-D page of the machine at one pose, to check a parameter file.");
  command->add_option("--pose", args.pose, "Platform pose q1..q6 (m, m, m, rad, rad, rad); rings at 0")
      ->type_name("q1,..,q6")
      ->capture_default_str();
  command->add_option("--out", args.out_file, "The page to write (HTML, opens offline in a browser)")
      ->type_name("FILE")
      ->check(require_non_empty, "", "NonEmpty")
      ->capture_default_str();
  add_common_options(*command, args.common);
  command->footer(
      "Writes one self-contained HTML file: base, legs, platform, rings and cabin at the pose, with\n"
      "the hinge numbers (b1..b6 on the base, a1..a6 on the platform), the frames of B and of every\n"
      "body and each leg's stroke range leg_min..leg_max drawn; the table gives L, the static leg\n"
      "forces F and the stroke margins. Exit 3 if the pose puts a leg outside the leg limits (the\n"
      "page is still written, to show which) or its leg lengths are not finite.\n"
      "Example (the default machine, platform raised 5 cm and turned 10 degrees):\n"
      "  flightsim view --pose 0,0,0.05,0,0,0.1745 --out view.html");
  return command;
}

namespace {

// CLI11's own wording, our prefix, and a pointer to the help of the command being parsed.
std::string failure_message(const CLI::App* app, const CLI::Error& error) {
  const auto selected = app->get_subcommands();
  const std::string command = selected.empty() ? "flightsim" : "flightsim " + selected.front()->get_name();
  return fmt::format("flightsim: error: {}\nRun '{} --help' for usage.\n", error.what(), command);
}

}  // namespace

void define_command_line(CLI::App& app) {
  app.description(kAppDescription);
  app.footer(kAppFooter);
  // At most one command; "none" is reported by the caller, so that an unknown command word is
  // reported as such ("not expected: frob") instead of as a missing command.
  app.require_subcommand(0, 1);
  app.failure_message(failure_message);
}

}  // namespace flightsim::cli
