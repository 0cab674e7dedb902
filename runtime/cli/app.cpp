// flightsim command line: parse, validate the values, run the chosen command, map errors to exit codes.
#include "runtime/cli/app.h"

#include <exception>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "runtime/cli/command_line.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/forward_options.h"
#include "runtime/cli/vector_argument.h"
#include "runtime/params/params.h"
#include "runtime/pipeline/closed_loop_simulate.h"
#include "runtime/pipeline/simulate.h"
#include "runtime/engine/solver.h"

namespace flightsim::cli {
namespace {

constexpr const char* kDefaultsLabel = "built-in defaults";

Solver make_solver(const CommonArgs& args) {
  const ref::Params params =
      args.config.empty() ? ref::default_params() : ref::load_params_file(args.config);
  const Engine engine = args.engine == "reference" ? Engine::Reference : Engine::Generated;
  return Solver(params, engine);
}

int run_fk_command(const FkArgs& args, std::ostream& out, std::ostream& err) {
  const ref::Vec6 legs = parse_vector(args.legs, "--legs", 6);
  for (Eigen::Index i = 0; i < legs.size(); ++i) {
    if (!(legs[i] > 0.0)) {
      throw ref::InputError(
          fmt::format("--legs: element {} must be a positive length in m, got {}", i + 1, legs[i]));
    }
  }
  const ref::Vec6 guess = parse_vector(args.guess, "--guess", 6);
  return run_fk(make_solver(args.common), legs, guess, out, err);
}

int run_simulate_command(const SimulateArgs& args, const ForwardArgs& forward, std::ostream& out,
                         std::ostream& err) {
  SimulateOptions options;
  options.scenario = args.scenario;
  if (!args.trajectory.empty()) {
    options.trajectory_file = args.trajectory;
  }
  if (!args.duration.empty()) {
    options.duration = parse_positive_number(args.duration, "--duration");
  }
  options.rate = parse_positive_number(args.rate, "--rate");
  options.out_dir = args.out_dir;
  options.plots = !args.no_plots;
  options.params_label = args.common.config.empty() ? kDefaultsLabel : args.common.config;
  const std::optional<ClosedLoopOptions> closed_loop = closed_loop_options(forward);
  const Solver solver = make_solver(args.common);
  if (closed_loop) return run_closed_loop_simulate(solver, options, *closed_loop, out, err);
  return run_simulate(solver, options, out, err);
}

int dispatch(const Commands& commands, const Arguments& args, const ForwardArgs& forward, std::ostream& out,
             std::ostream& err) {
  if (commands.ik->parsed()) {
    const ref::Vec6 pose = parse_vector(args.ik.pose, "--pose", 6);
    return run_ik(make_solver(args.ik.common), pose, out, err);
  }
  if (commands.fk->parsed()) {
    return run_fk_command(args.fk, out, err);
  }
  if (commands.id->parsed()) {
    const ref::Vec9 q = parse_vector(args.id.q, "--q", 9);
    const ref::Vec9 qd = parse_vector(args.id.qd, "--qd", 9);
    const ref::Vec9 qdd = parse_vector(args.id.qdd, "--qdd", 9);
    return run_id(make_solver(args.id.common), q, qd, qdd, out, err);
  }
  if (commands.fd->parsed()) {
    const ref::Vec9 q = parse_vector(args.fd.q, "--q", 9);
    const ref::Vec9 qd = parse_vector(args.fd.qd, "--qd", 9);
    const ref::Vec6 forces = parse_vector(args.fd.forces, "--F", 6);
    const ref::Vec3 torques = parse_vector(args.fd.torques, "--M", 3);
    return run_fd(make_solver(args.fd.common), q, qd, forces, torques, out, err);
  }
  if (commands.simulate->parsed()) {
    return run_simulate_command(args.simulate, forward, out, err);
  }
  err << "flightsim: error: a command is required (ik, fk, id, fd or simulate)\n"
         "Run 'flightsim --help' for usage.\n";
  return kExitBadInput;
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    CLI::App app{"", "flightsim"};
    Arguments args;
    const Commands commands = define_command_line(app, args);
    ForwardArgs forward;
    add_forward_options(*commands.simulate, forward);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
      // CLI11 has its own exit codes (106 for a missing option, ...); INTERFACE.md has 2.
      return app.exit(error, out, err) == 0 ? kExitOk : kExitBadInput;
    }
    return dispatch(commands, args, forward, out, err);
  } catch (const ref::InputError& error) {
    err << "flightsim: error: " << error.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& error) {
    err << "flightsim: internal error (this is a bug in flightsim): " << error.what() << '\n';
    return kExitInternalError;
  } catch (...) {
    err << "flightsim: internal error (this is a bug in flightsim): unknown exception\n";
    return kExitInternalError;
  }
}

}  // namespace flightsim::cli
