// The flightsim command table: each row adds one subcommand and runs it from its parsed options.
#include "runtime/cli/command_table.h"

#include <array>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "runtime/cli/commands.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/forward_options.h"
#include "runtime/cli/import_command.h"
#include "runtime/cli/leg_limit_check.h"
#include "runtime/cli/vector_argument.h"
#include "runtime/engine/solver.h"
#include "params/params.h"
#include "runtime/pipeline/simulate.h"
#include "runtime/pipeline/view_pose.h"

namespace flightsim::cli {
namespace {

constexpr const char* kDefaultsLabel = "built-in defaults";

Solver make_solver(const CommonArgs& args) {
  const params::Params params =
      args.config.empty() ? params::default_params() : params::load_params_file(args.config);
  const Engine engine = args.engine == "reference" ? Engine::Reference : Engine::Generated;
  return Solver(params, engine);
}

int run_ik_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  const IkArgs& args = all.ik;
  const params::Vec6 pose = parse_vector(args.pose, "--pose", 6);
  return run_ik(make_solver(args.common), pose, out, err);
}

int run_fk_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  const FkArgs& args = all.fk;
  const params::Vec6 legs = parse_vector(args.legs, "--legs", 6);
  for (Eigen::Index i = 0; i < legs.size(); ++i) {
    if (!(legs[i] > 0.0)) {
      throw params::InputError(
          fmt::format("--legs: element {} must be a positive length in m, got {}", i + 1, legs[i]));
    }
  }
  const params::Vec6 guess = parse_vector(args.guess, "--guess", 6);
  return run_fk(make_solver(args.common), legs, guess, out, err);
}

int run_id_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  const IdArgs& args = all.id;
  const params::Vec9 q = parse_vector(args.q, "--q", 9);
  const params::Vec9 qd = parse_vector(args.qd, "--qd", 9);
  const params::Vec9 qdd = parse_vector(args.qdd, "--qdd", 9);
  return run_id(make_solver(args.common), q, qd, qdd, out, err);
}

int run_fd_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  const FdArgs& args = all.fd;
  const params::Vec9 q = parse_vector(args.q, "--q", 9);
  const params::Vec9 qd = parse_vector(args.qd, "--qd", 9);
  const params::Vec6 forces = parse_vector(args.forces, "--F", 6);
  const params::Vec3 torques = parse_vector(args.torques, "--M", 3);
  return run_fd(make_solver(args.common), q, qd, forces, torques, out, err);
}

// The simulation reports an outcome; only here does it become an exit status. --duration and --rate are
// only parsed here: make_sample_grid is the one check of their values.
int run_simulate_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  const SimulateArgs& args = all.simulate;
  SimulateOptions options;
  options.scenario = args.scenario;
  if (!args.trajectory.empty()) {
    options.trajectory_file = args.trajectory;
  }
  if (!args.duration.empty()) {
    options.duration = parse_number(args.duration, "--duration");
  }
  options.rate = parse_number(args.rate, "--rate");
  options.out_dir = args.out_dir;
  options.plots = !args.no_plots;
  options.params_label = args.common.config.empty() ? kDefaultsLabel : args.common.config;
  options.closed_loop = closed_loop_options(args.forward);
  const SimulationOutcome outcome = run_simulate(make_solver(args.common), options, out, err);
  if (outcome.completed()) return kExitOk;
  err << "flightsim simulate: " << outcome.message << '\n';
  return kExitNumericalFailure;
}

// The page is written even for a pose outside the leg limits: seeing which leg is out is the point.
int run_view_command(const Arguments& all, std::ostream& /*out*/, std::ostream& err) {
  const ViewArgs& args = all.view;
  ViewPoseOptions options;
  options.pose = parse_vector(args.pose, "--pose", 6);
  options.out_file = args.out_file;
  options.params_label = args.common.config.empty() ? kDefaultsLabel : args.common.config;
  const Solver solver = make_solver(args.common);
  const Sample sample = pose_sample(solver, options.pose);
  if (!sample.L.allFinite()) {
    err << "flightsim view: numerical failure: non-finite leg lengths at --pose " << args.pose << '\n';
    return kExitNumericalFailure;
  }
  write_pose_page(solver, sample, options);
  err << "flightsim view: wrote " << options.out_file << '\n';
  if (const auto violation = describe_leg_limit_violations(sample.L, solver.params().limits)) {
    err << "flightsim view: numerical failure: pose outside the leg limits: " << *violation << '\n';
    return kExitNumericalFailure;
  }
  return kExitOk;
}

int run_import_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  return run_import(all.import, out, err);
}

constexpr std::array<CommandEntry, 7> kCommands{{
    {[](CLI::App& app, Arguments& args) { return define_ik(app, args.ik); }, run_ik_command},
    {[](CLI::App& app, Arguments& args) { return define_fk(app, args.fk); }, run_fk_command},
    {[](CLI::App& app, Arguments& args) { return define_id(app, args.id); }, run_id_command},
    {[](CLI::App& app, Arguments& args) { return define_fd(app, args.fd); }, run_fd_command},
    {[](CLI::App& app, Arguments& args) { return define_simulate(app, args.simulate); }, run_simulate_command},
    {[](CLI::App& app, Arguments& args) { return define_view(app, args.view); }, run_view_command},
    {[](CLI::App& app, Arguments& args) { return define_import(app, args.import); }, run_import_command},
}};

}  // namespace

std::span<const CommandEntry> command_table() { return kCommands; }

}  // namespace flightsim::cli
