// The flightsim command table: each row adds one subcommand and runs it from its parsed options.
#include "runtime/cli/command_table.h"

#include <array>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "params/params.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/forward_options.h"
#include "runtime/cli/import_command.h"
#include "runtime/cli/leg_limit_check.h"
#include "runtime/cli/vector_argument.h"
#include "runtime/cli/workspace_command.h"
#include "runtime/engine/solver.h"
#include "runtime/pipeline/simulate.h"
#include "runtime/pipeline/view_pose.h"

namespace flightsim::cli {
namespace {

constexpr const char* kDefaultsLabel = "built-in defaults";

Solver make_solver(const CommonArgs& args) {
  const params::Params params = args.config.empty() ? params::default_params() : params::load_params_file(args.config);
  const Engine engine = args.engine == "reference" ? Engine::Reference : Engine::Generated;
  return Solver(params, engine);
}

std::string params_label(const CommonArgs& args) { return args.config.empty() ? kDefaultsLabel : args.config; }

std::string rings_text(std::size_t rings) { return fmt::format("{} ring{}", rings, rings == 1 ? "" : "s"); }

// One value per coordinate q1..q(6+n) of the solver's machine.
params::VecQ parse_coordinates(std::string_view text, std::string_view name, const Solver& solver,
                               const CommonArgs& args) {
  const params::Params& p = solver.params();
  return parse_machine_vector(text, name, p.coordinate_count(),
                              fmt::format("6 + {} of {}", rings_text(p.rings.size()), params_label(args)));
}

// fd's ring torques: one per ring, and no --M at all for a machine without rings.
params::VecM parse_ring_torques(const std::string& text, const Solver& solver, const CommonArgs& args) {
  const std::size_t rings = solver.params().rings.size();
  if (rings == 0) {
    if (!text.empty())
      throw params::InputError(
          fmt::format("--M: {} has no rings, so fd takes no ring torques; leave --M out", params_label(args)));
    return params::VecM(0);
  }
  if (text.empty())
    throw params::InputError(
        fmt::format("--M is required for the {} of {} (M1..M{}, N·m)", rings_text(rings), params_label(args), rings));
  return parse_machine_vector(text, "--M", static_cast<int>(rings),
                              fmt::format("one per ring: {} of {}", rings_text(rings), params_label(args)));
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
  const Solver solver = make_solver(args.common);
  params::require_platform(solver.params(), "id");
  const params::VecQ q = parse_coordinates(args.q, "--q", solver, args.common);
  const params::VecQ qd = parse_coordinates(args.qd, "--qd", solver, args.common);
  const params::VecQ qdd = parse_coordinates(args.qdd, "--qdd", solver, args.common);
  return run_id(solver, q, qd, qdd, out, err);
}

int run_fd_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  const FdArgs& args = all.fd;
  const Solver solver = make_solver(args.common);
  params::require_platform(solver.params(), "fd");
  const params::VecQ q = parse_coordinates(args.q, "--q", solver, args.common);
  const params::VecQ qd = parse_coordinates(args.qd, "--qd", solver, args.common);
  const params::Vec6 forces = parse_vector(args.forces, "--F", 6);
  const params::VecM torques = parse_ring_torques(args.torques, solver, args.common);
  return run_fd(solver, q, qd, forces, torques, out, err);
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
  options.params_label = params_label(args.common);
  const Solver solver = make_solver(args.common);
  params::require_platform(solver.params(), "simulate");
  options.closed_loop = closed_loop_options(args.forward, solver.params().coordinate_count());
  const SimulationOutcome outcome = run_simulate(solver, options, out, err);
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
  options.params_label = params_label(args.common);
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

int run_workspace_command(const Arguments& all, std::ostream& out, std::ostream& err) {
  return run_workspace(all.workspace, out, err);
}

constexpr std::array<CommandEntry, 8> kCommands{{
    {[](CLI::App& app, Arguments& args) { return define_ik(app, args.ik); }, run_ik_command},
    {[](CLI::App& app, Arguments& args) { return define_fk(app, args.fk); }, run_fk_command},
    {[](CLI::App& app, Arguments& args) { return define_id(app, args.id); }, run_id_command},
    {[](CLI::App& app, Arguments& args) { return define_fd(app, args.fd); }, run_fd_command},
    {[](CLI::App& app, Arguments& args) { return define_simulate(app, args.simulate); }, run_simulate_command},
    {[](CLI::App& app, Arguments& args) { return define_view(app, args.view); }, run_view_command},
    {[](CLI::App& app, Arguments& args) { return define_import(app, args.import); }, run_import_command},
    {[](CLI::App& app, Arguments& args) { return define_workspace(app, args.workspace); }, run_workspace_command},
}};

}  // namespace

std::span<const CommandEntry> command_table() { return kCommands; }

}  // namespace flightsim::cli
