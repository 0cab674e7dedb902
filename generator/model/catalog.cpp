// flightsim::model - the catalog as a table: each row is one generated function (name, doc, inputs,
// outputs, calls) whose values come from kinematics, assembly_mode and dynamics; nothing is derived
// here. A new function is one new row in kinematics_rows or dynamics_rows. Rows are built only when
// selected, and the model pieces they share (SharedPiece) only when a built row reads them.
#include "generator/model/catalog.h"

#include <algorithm>
#include <array>
#include <functional>
#include <set>
#include <string_view>

#include <fmt/format.h>

#include "generator/codegen/arguments.h"
#include "generator/codegen/error.h"
#include "generator/codegen/linear_solve_specs.h"
#include "generator/codegen/struct_input.h"
#include "generator/model/assembly_mode.h"
#include "generator/model/dynamics.h"
#include "generator/model/kinematics.h"
#include "generator/model/shared_piece.h"
#include "generator/model/workspace_margin.h"
#include "generator/sym/check.h"
#include "generator/sym/geometry_branch_free.h"
#include "generator/sym/linear_solve.h"

namespace flightsim::model {
namespace {

using codegen::Argument;
using codegen::call_result;
using codegen::FunctionSpec;
using codegen::input;
using codegen::output;
using codegen::scalar_output;
using codegen::vector_of;

/// What a row derives when it is built: its outputs, and the calls they read.
struct Body {
  std::vector<Argument> outputs;
  std::vector<codegen::Call> calls = {};
};

/// One catalog row: a function's name, doc and inputs, how to derive its body, and the functions the
/// body calls (known before it is derived, so that a selection keeps its callees; checked after).
struct Row {
  std::string name;
  std::string doc;
  std::vector<Argument> inputs;
  std::function<Body()> body;
  std::vector<std::string> callees = {};
};

/// A row whose spec is cheap to build up front (its values are calls' results): its callees are its calls'.
Row prebuilt(FunctionSpec spec) {
  std::vector<std::string> callees;
  for (const codegen::Call& call : spec.calls) callees.push_back(call.callee);
  return {std::move(spec.name), std::move(spec.doc), std::move(spec.inputs),
          [body = Body{std::move(spec.outputs), std::move(spec.calls)}] { return body; }, std::move(callees)};
}

/// The leg pieces the kinematic and dynamic rows share.
struct LegPieces {
  SharedPiece<Legs> legs;
  SharedPiece<sym::Matrix<6, 6>> jacobian;
};

/// One Newton-Raphson step pose <- pose - J(pose)^-1 (L(pose) - legs), written as calls of leg_lengths,
/// leg_jacobian and solve_6x6: one copy of each in firmware, shared by the five steps.
FunctionSpec forward_kinematics_step(sym::Graph& g, const sym::Vector<6>& pose, const sym::Vector<6>& measured,
                                     const Argument& legs_in, const Argument& pose_in) {
  const Argument lengths = call_result<6>(g, "lengths", "length");
  const Argument jacobian = call_result<6, 6>(g, "jacobian", "jacobian_");
  const Argument delta = call_result<6>(g, "delta", "dq");
  return {"forward_kinematics_step",
          "One Newton-Raphson step towards the pose with the given leg lengths: pose - J(pose)^-1 (L(pose) - legs).",
          {legs_in, pose_in},
          {output("next_pose", pose - vector_of<6>(g, delta), "pose q1..q6 after the step", "m, rad")},
          {{"leg_lengths", {pose_in}, lengths},
           {"leg_jacobian", {pose_in}, jacobian},
           {"solve_6x6", {jacobian, output("residual", vector_of<6>(g, lengths) - measured, "", "")}, delta}}};
}

/// forward_kinematics: kForwardKinematicsSteps calls of forward_kinematics_step, from `guess`.
FunctionSpec forward_kinematics(sym::Graph& g, const Argument& legs_in, const Argument& guess_in) {
  std::vector<codegen::Call> steps;
  Argument pose = guess_in;
  for (int step = 1; step <= kForwardKinematicsSteps; ++step) {
    Argument next = call_result<6>(g, fmt::format("step{}", step), fmt::format("p{}_", step));
    steps.push_back({"forward_kinematics_step", {legs_in, pose}, next});
    pose = std::move(next);
  }
  return {"forward_kinematics",
          fmt::format("Pose with the given leg lengths: {} Newton-Raphson steps from `guess`, each a branch-free\n"
                      "Householder solve with the analytic Jacobian. From the home pose (guess = 0) every pose with\n"
                      "|q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..q6| <= 0.25 rad converges to 1e-12 m in leg length\n"
                      "(default parameters). Nothing is checked here; before using the result the caller must check\n"
                      "(1) convergence: max_i |leg_lengths(result)_i - legs_i| within its tolerance, and (2) the\n"
                      "assembly mode: assembly_mode_ok(result) > 0, since Newton may converge to another solution\n"
                      "of the same legs (e.g. the platform mirrored below the base) from a poor guess.",
                      kForwardKinematicsSteps),
          {legs_in, guess_in},
          {output("pose", vector_of<6>(g, pose), "pose q1..q6", "m, rad")},
          std::move(steps)};
}

/// Names of the coordinates q1..q(6+n) for the doc comments, e.g. "pose, then outer, middle ring angles".
std::string coordinates_doc(int rings) {
  static constexpr std::array<const char*, 3> kRing = {"outer", "middle", "inner"};
  if (rings == 0) return "coordinates q1..q6 (the platform pose)";
  std::string names;
  for (int k = 0; k < rings; ++k) names += fmt::format("{}{}", k == 0 ? "" : ", ", kRing[static_cast<std::size_t>(k)]);
  return fmt::format("coordinates q1..q{} (pose, then {} ring angle{})", 6 + rings, names, rings > 1 ? "s" : "");
}

/// " ; M1, M2, M3" (the ring torques' part of the actuation), "" without rings.
std::string torque_list(int rings) {
  std::string list;
  for (int k = 0; k < rings; ++k) list += fmt::format("{}M{}", k == 0 ? " ; " : ", ", k + 1);
  return list;
}

/// Rows emitted only when SolverOptions::functions names them: the kernels of `flightsim workspace`'s scans.
constexpr std::array<std::string_view, 3> kOnRequest{"stroke_margin", "geometric_margin", "inverse_condition"};

bool on_request(const std::string& name) { return std::ranges::find(kOnRequest, name) != kOnRequest.end(); }

/// workspace_margin in the parts a scan asks for separately, so that it pays for the limits its file
/// states and for kappa only where it needs it: the leg strokes alone, every limit but the condition
/// number, and 1 / kappa (the condition limit is max_condition * inverse_condition - 1, index 33).
std::vector<Row> scan_rows(sym::Graph& g, const ModelParameters& p, const Coordinates& c,
                           const SharedPiece<Legs>& legs_at_q, const Argument& pose_in) {
  LimitParameters geometric = *p.limits;
  geometric.max_condition.reset();
  LimitParameters stroke = geometric;
  stroke.base_joint_angle.reset();
  stroke.platform_joint_angle.reset();
  stroke.leg_diameter.reset();
  const auto margin_row = [&](std::string name, std::string doc, const LimitParameters& limits) {
    return Row{std::move(name), std::move(doc), {pose_in}, [&g, &p, &c, legs_at_q, limits] {
                 const WorkspaceMargin m = workspace_margin(g, p, limits, c, *legs_at_q);
                 return Body{{scalar_output("margin", m.margin, "smallest normalised margin, >= 0 inside", "1"),
                              scalar_output("limit", m.limit, "its limit index (an exact integer)", "1")}};
               }};
  };
  return {
      margin_row("stroke_margin", "workspace_margin over the leg strokes alone (limits 0..5).", stroke),
      margin_row("geometric_margin",
                 "workspace_margin over every limit but the condition number (limits 0..32), the same margins\n"
                 "and the same choice among equal ones.",
                 geometric),
      {"inverse_condition",
       fmt::format("1 / kappa (docs/model.md, Workspace): sigma_min / sigma_max of the scaled leg Jacobian, rows\n"
                   "(s_i, (R_P a_i x s_i) / l), l the mean |a_i|; in [0, 1], 0 at a singularity. The same {} sweeps\n"
                   "of one-sided Jacobi as workspace_margin's condition limit.",
                   sym::kJacobiSweeps),
       {pose_in},
       [&g, &p, legs_at_q] {
         return Body{{scalar_output("inverse", inverse_condition(g, p, *legs_at_q), "sigma_min / sigma_max", "1")}};
       }}};
}

/// The pose-only functions: legs, their rates, the Jacobian, forward kinematics and the assembly mode.
std::vector<Row> kinematics_rows(sym::Graph& g, const ModelParameters& p, const Coordinates& c,
                                 const LegPieces& leg_pieces) {
  const sym::Vector<6> pose = vector_part<6>(c.q), pose_rate = vector_part<6>(c.qd), pose_acc = vector_part<6>(c.qdd);
  const SharedPiece<Legs>& legs_at_q = leg_pieces.legs;
  const SharedPiece<sym::Matrix<6, 6>>& jacobian = leg_pieces.jacobian;
  const SharedPiece<LegRates> rates([legs_at_q, &c] { return leg_rates(*legs_at_q, c); });
  const sym::Vector<6> measured = sym::symbol_vector<6>(g, "L"), guess = sym::symbol_vector<6>(g, "guess");
  const Argument pose_in =
      input("pose", pose, "platform pose q1..q6 (position of A in B, then X-Y-Z angles)", "m, rad");
  const Argument rate_in = input("pose_rate", pose_rate, "pose rates qd1..qd6", "m/s, rad/s");
  const Argument acc_in = input("pose_acc", pose_acc, "pose accelerations qdd1..qdd6", "m/s^2, rad/s^2");
  const Argument legs_in = input("legs", measured, "measured leg lengths L1..L6", "m");
  std::vector<Row> rows{
      {"leg_lengths",
       "Leg lengths L_i = |p + R_P a_i - b_i| (docs/model.md, Kinematics).",
       {pose_in},
       [legs_at_q] { return Body{{output("lengths", legs_at_q->length, "leg lengths L1..L6", "m")}}; }},
      {"leg_jacobian",
       "Leg Jacobian dL/d(q1..q6), derived symbolically.",
       {pose_in},
       [jacobian] { return Body{{output("jacobian", *jacobian, "row i: gradient of L_i", "m/m, m/rad")}}; }},
      {"leg_rates",
       "Leg rates dL/dt, the time derivative of leg_lengths.",
       {pose_in, rate_in},
       [rates] { return Body{{output("rates", rates->rate, "leg rates Ld1..Ld6", "m/s")}}; }},
      {"leg_accelerations",
       "Leg accelerations d2L/dt2, the second time derivative of leg_lengths.",
       {pose_in, rate_in, acc_in},
       [rates] { return Body{{output("accelerations", rates->acceleration, "Ldd1..Ldd6", "m/s^2")}}; }},
      prebuilt(forward_kinematics_step(g, pose, measured, legs_in, pose_in)),
      prebuilt(forward_kinematics(g, legs_in, input("guess", guess, "starting pose", "m, rad"))),
      {"assembly_mode_ok",
       "Signed margin of the machine's own assembly mode at `pose`: > 0 inside it, 1 at home. The smallest of\n"
       "det N(pose) / det N(home) (N: the leg lines' Pluecker rows (s_i, R_P a_i x s_i); its sign changes only\n"
       "through a parallel singularity), min_i l_i,z(pose) / l_i,z(home) (every platform hinge above the base\n"
       "plane) and (R_P e_z).e_z (platform not turned over). Check it on every forward_kinematics result.\n"
       "The min is branch-free; within a few ulps of the border it may give 0, never the wrong sign.",
       {pose_in},
       [&g, &p, &c, legs_at_q] {
         return Body{{scalar_output("margin", assembly_mode_margin(g, p, c, *legs_at_q),
                                    "assembly-mode margin, > 0 inside", "1")}};
       }},
  };
  if (!p.limits) return rows;  // a baked file without leg limits has no workspace
  rows.push_back(
      {"workspace_margin",
       fmt::format("Smallest normalised margin to the workspace limits (docs/model.md, Workspace), >= 0 inside all of\n"
                   "them, and which limit it is: 0..5 leg i+1's stroke, min(L - leg_min, leg_max - L) / (leg_max -\n"
                   "leg_min); 6..11 base and 12..17 platform joint i+1, (limit - angle) / limit; 18..32 the leg pairs\n"
                   "(1,2), (1,3), .., (5,6) without a common hinge, (distance - leg_diameter) / leg_diameter; 33 the\n"
                   "condition number, max_condition / kappa - 1 (-1 at a singularity). Only stated limits take part:\n"
                   "{}.\n"
                   "Branch-free: the min by exact selections (the first of equal margins wins), the angles by\n"
                   "half-angle steps and a series, kappa by {} sweeps of one-sided Jacobi on the scaled leg Jacobian.",
                   p.limits->runtime_inputs
                       ? "those of params that are not 0, and leg pairs whose hinges are 1e-9 m apart or more"
                       : "those of the parameter file this solver was generated from",
                   sym::kJacobiSweeps),
       {pose_in},
       [&g, &p, &c, legs_at_q] {
         const WorkspaceMargin margin = workspace_margin(g, p, *p.limits, c, *legs_at_q);
         return Body{{scalar_output("margin", margin.margin, "smallest normalised margin, >= 0 inside", "1"),
                      scalar_output("limit", margin.limit, "its limit index 0..33 (an exact integer)", "1")}};
       }});
  for (Row& row : scan_rows(g, p, c, legs_at_q, pose_in)) rows.push_back(std::move(row));
  return rows;
}

/// The functions of the equations of motion for a machine with `Rings` rings (N = 6 + Rings coordinates).
template <int Rings>
std::vector<Row> dynamics_rows(sym::Graph& g, const ModelParameters& p, const Coordinates& c,
                               const LegPieces& leg_pieces) {
  static constexpr int N = 6 + Rings;  // static: the rows' builders read it without capturing it
  const sym::Vector<N> q = vector_part<N>(c.q), qd = vector_part<N>(c.qd), qdd = vector_part<N>(c.qdd);
  const SharedPiece<Legs>& legs_at_q = leg_pieces.legs;
  const SharedPiece<BodyMotion> motion([&p, &c] { return body_motion(p, c); });
  const SharedPiece<EquationsOfMotion<N>> eom(
      [&p, &c, motion, jacobian = leg_pieces.jacobian] { return equations_of_motion<N>(p, c, *motion, *jacobian); });
  const sym::Vector<6> leg_force_in = sym::symbol_vector<6>(g, "F");
  std::vector<sym::Expr> ring_torque_in;
  for (int k = 0; k < Rings; ++k) ring_torque_in.push_back(sym::symbol(g, fmt::format("M{}", k + 1)));

  const std::string q_doc = coordinates_doc(Rings);
  const Argument q_in = input("q", q, q_doc, "m, rad");
  const Argument qd_in = input("qd", qd, fmt::format("rates qd1..qd{}", N), "m/s, rad/s");
  const Argument qdd_in = input("qdd", qdd, fmt::format("accelerations qdd1..qdd{}", N), "m/s^2, rad/s^2");
  const Argument f_in = input("F", leg_force_in, "leg forces F1..F6, > 0 pushes the platform away", "N");
  std::vector<Argument> fd_inputs{q_in, qd_in, f_in};
  if constexpr (Rings > 0) {
    fd_inputs.push_back(
        input("M", vector_part<Rings>(ring_torque_in), fmt::format("ring motor torques M1..M{}", Rings), "N m"));
  }
  return {
      {"inverse_dynamics",
       "Coupled Newton-Euler inverse dynamics (docs/model.md, Dynamics): leg forces from the 6x6 system of eq. 25 with "
       "the\n"
       "rings' reaction (branch-free Householder solve for F_i / L_i, on the columns scaled by the leg lengths,\n"
       "with moments about leg 1's platform hinge so that the first reflection acts on three rows), and ring\n"
       "torques carrying the outboard rings.",
       {q_in, qd_in, qdd_in},
       [&p, legs_at_q, motion] {
         const LegForceSystem system = leg_force_system(p, *legs_at_q, *motion);
         // The solve is written into the function (not a call of solve_6x6) so that it folds the three
         // zeros of column 1 and shares |l_1| with the leg lengths.
         const sym::Vector<6> forces_per_length = sym::householder_solve(system.matrix, system.rhs);
         Body body{{output("F", leg_forces(*legs_at_q, forces_per_length), "leg forces F1..F6", "N")}};
         if constexpr (Rings > 0) {
           const sym::Vector<Rings> torques = vector_part<Rings>(ring_torques(p, *motion));
           body.outputs.push_back(output("M", torques, fmt::format("ring torques M1..M{}", Rings), "N m"));
         }
         return body;
       }},
      {"mass_matrix",
       "Mass matrix M(q) = dQ/dqdd of the generalised forces (symmetric positive definite).",
       {q_in},
       [eom] {
         return Body{
             {output("mass", eom->mass, fmt::format("{0}x{0} mass matrix in q coordinates", N), "kg, kg m, kg m^2")}};
       }},
      {"forward_dynamics",
       fmt::format("Accelerations qdd from M(q) qdd + h(q, qd) = (J_L^T F{}) (docs/model.md, Dynamics),\n"
                   "solved by a branch-free LDL^T factorisation of the mass matrix.",
                   torque_list(Rings)),
       std::move(fd_inputs),
       [eom, leg_force_in, ring_torque_in] {
         const sym::Vector<N> qdd_under_efforts = accelerations(*eom, efforts<N>(leg_force_in, ring_torque_in));
         return Body{{output("qdd", qdd_under_efforts, fmt::format("accelerations qdd1..qdd{}", N), "m/s^2, rad/s^2")}};
       }},
      {"bias_forces",
       "Velocity and gravity terms h(q, qd) = Q(q, qd, 0).",
       {q_in, qd_in},
       [eom] { return Body{{output("bias", eom->bias, fmt::format("h1..h{}", N), "N, N m")}}; }},
      {"energy",
       "Total energy E (kinetic + potential, docs/model.md power balance).",
       {q_in, qd_in},
       [&g, &p, motion] { return Body{{output("energy", sym::Vector<1>(g, {energy(p, *motion)}), "E", "J")}}; }},
  };
}

/// The gimbal singularity measure of a three-ring turntable.
Row gimbal_determinant_row(const ModelParameters& p, const Coordinates& c) {
  return {"gimbal_determinant",
          "Gimbal singularity measure det W, W = [R_P u_1, R_1 u_2, R_2 u_3] (the rings' joint axes in B as\n"
          "columns, docs/model.md): 0 where the ring-rate map loses rank, |det W| <= 1 (unit axes). For the\n"
          "default axes x, y, z it equals cos q8.",
          {input("q", vector_part<9>(c.q), coordinates_doc(3), "m, rad")},
          [&p, &c] { return Body{{scalar_output("det", gimbal_determinant(p, c), "det W", "1")}}; }};
}

/// The specs of the rows that `names` selects, and of the rows they call; every row but the
/// on-request ones when `names` is empty. Throws codegen::Error naming an unknown function and listing
/// the known ones. Only these rows are built.
std::vector<FunctionSpec> build_selected(const std::vector<Row>& rows, const std::vector<std::string>& names) {
  std::set<std::string> keep;
  for (const std::string& name : names) {
    if (std::ranges::none_of(rows, [&](const Row& row) { return row.name == name; })) {
      std::string known;
      for (const Row& row : rows) known += (known.empty() ? "" : ", ") + row.name;
      throw codegen::Error(fmt::format("--functions: this solver has no function '{}'; it has {}", name, known));
    }
    keep.insert(name);
  }
  if (names.empty())
    for (const Row& row : rows)
      if (!on_request(row.name)) keep.insert(row.name);
  // A callee precedes its callers: one pass from the back collects the callees of callees too.
  for (auto row = rows.rbegin(); row != rows.rend(); ++row)
    if (keep.contains(row->name)) keep.insert(row->callees.begin(), row->callees.end());
  std::vector<FunctionSpec> specs;
  for (const Row& row : rows) {
    if (!keep.contains(row.name)) continue;
    Body body = row.body();
    for (const codegen::Call& call : body.calls)
      FLIGHTSIM_CHECK(std::ranges::find(row.callees, call.callee) != row.callees.end(),
                      "catalog: a row calls a function it does not list among its callees");
    specs.push_back({row.name, row.doc, row.inputs, std::move(body.outputs), std::move(body.calls)});
  }
  return specs;
}

/// The selected solver functions for `Rings` rings, built in `g` from parameters `p` (symbols or
/// constants); the dynamics only when the parameters have a platform body.
template <int Rings>
std::vector<FunctionSpec> solver_functions(sym::Graph& g, const ModelParameters& p, bool with_dynamics,
                                           const std::vector<std::string>& names) {
  const Coordinates c = make_coordinates(g, Rings);
  const SharedPiece<Legs> legs_at_q([&g, &p, &c] { return legs(g, p, c); });
  const LegPieces leg_pieces{legs_at_q,
                             SharedPiece<sym::Matrix<6, 6>>([legs_at_q, &c] { return leg_jacobian(*legs_at_q, c); })};
  std::vector<Row> rows{prebuilt(codegen::solve_6x6_spec(g))};
  for (Row& row : kinematics_rows(g, p, c, leg_pieces)) rows.push_back(std::move(row));
  if constexpr (Rings == 3) rows.push_back(gimbal_determinant_row(p, c));
  if (with_dynamics)
    for (Row& row : dynamics_rows<Rings>(g, p, c, leg_pieces)) rows.push_back(std::move(row));
  return build_selected(rows, names);
}

std::vector<FunctionSpec> solver_functions(sym::Graph& g, const ModelParameters& p, bool with_dynamics,
                                           const std::vector<std::string>& names) {
  switch (p.rings.size()) {
    case 0: return solver_functions<0>(g, p, with_dynamics, names);
    case 1: return solver_functions<1>(g, p, with_dynamics, names);
    case 2: return solver_functions<2>(g, p, with_dynamics, names);
    case 3: return solver_functions<3>(g, p, with_dynamics, names);
    default: throw codegen::Error(fmt::format("{} rings: a turntable has at most 3", p.rings.size()));
  }
}

/// Not emitted: the leg-force system A, b and the ring torques before the solve, so that the report
/// can compare like with like against tools that hand the solve to a library (benchmarks/RESULTS.md).
template <int Rings>
FunctionSpec leg_force_system_spec(sym::Graph& g, const ModelParameters& p) {
  constexpr int N = 6 + Rings;
  const Coordinates c = make_coordinates(g, Rings);
  const BodyMotion motion = body_motion(p, c);
  const LegForceSystem system = leg_force_system(p, legs(g, p, c), motion);
  FunctionSpec spec{"inverse_dynamics_system",
                    "",
                    {input("q", vector_part<N>(c.q), "", ""), input("qd", vector_part<N>(c.qd), "", ""),
                     input("qdd", vector_part<N>(c.qdd), "", "")},
                    {output("A", system.matrix, "", ""), output("b", system.rhs, "", "")}};
  if constexpr (Rings > 0) spec.outputs.push_back(output("M", vector_part<Rings>(ring_torques(p, motion)), "", ""));
  return spec;
}

}  // namespace

codegen::HeaderFunctions solver_header(const SolverOptions& options) {
  codegen::HeaderFunctions header{
      {options.relative_path, options.namespace_name, "", options.source, options.scalar, {}, options.regenerate},
      {},
      {},
      {}};
  header.file.trig = options.trig;
  header.file.schedule = options.schedule;
  sym::Graph& g = header.graph;
  const std::size_t rings = options.params.rings.size();
  const int dof = 6 + static_cast<int>(rings);
  if (options.parameterized) {
    // Params<T> always carries the masses, so the runtime-parameter solver always has the dynamics.
    const SymbolicParameters symbolic = symbolic_parameters(g, rings);
    header.functions = solver_functions(g, symbolic.values, true, options.functions);
    codegen::add_struct_input(g, header.functions, symbolic.argument);
    header.file.description =
        fmt::format("{}-DOF flight simulator solver; every parameter is a runtime input (Params<T>).", dof);
    header.file.structs.push_back(params_struct(options.params));
    return header;
  }
  const ModelParameters constants = constant_parameters(g, options.params);
  const bool with_dynamics = options.params.platform.has_value();
  header.functions = solver_functions(g, constants, with_dynamics, options.functions);
  header.file.description =
      fmt::format("{}-DOF flight simulator solver with its parameters baked in as constants{}.", dof,
                  with_dynamics ? "" : " (kinematics only: the parameter file has no platform masses)");
  // The report's like-for-like row for inverse_dynamics (its system before the solve), when it is emitted.
  const bool with_inverse_dynamics =
      std::ranges::any_of(header.functions, [](const FunctionSpec& f) { return f.name == "inverse_dynamics"; });
  if (with_inverse_dynamics) {
    header.report_only.push_back(rings == 0   ? leg_force_system_spec<0>(g, constants)
                                 : rings == 1 ? leg_force_system_spec<1>(g, constants)
                                 : rings == 2 ? leg_force_system_spec<2>(g, constants)
                                              : leg_force_system_spec<3>(g, constants));
  }
  return header;
}

namespace {

/// The committed headers are this repository's: they are rewritten by its update-generated target.
const char* const kRegenerateCommitted =
    "To regenerate, change the generator or the templates and run\n"
    "//   cmake --build build --target update-generated";

}  // namespace

codegen::HeaderFunctions linear_solve_header() {
  codegen::HeaderFunctions header{{"flightsim/linear_solve.hpp",
                                   "flightsim::gen_linear",
                                   "Branch-free solves of small dense linear systems (as used by the solvers).",
                                   "generator/sym/linear_solve.cpp",
                                   "",
                                   {},
                                   kRegenerateCommitted},
                                  {},
                                  {},
                                  {}};
  header.functions.push_back(codegen::solve_6x6_spec(header.graph));
  header.functions.push_back(codegen::solve_spd_9x9_spec(header.graph));
  return header;
}

std::vector<codegen::HeaderFunctions> committed_headers() {
  const params::Params defaults = params::default_params();
  std::vector<codegen::HeaderFunctions> headers;
  headers.push_back(solver_header({"flightsim/default_solver.hpp",
                                   "flightsim::gen_default",
                                   "",
                                   false,
                                   defaults,
                                   "generator/model with the default parameters of docs/model.md",
                                   kRegenerateCommitted,
                                   codegen::Trig::kernel,
                                   codegen::Schedule::latency,
                                   {}}));
  headers.push_back(solver_header({"flightsim/solver.hpp",
                                   "flightsim::gen",
                                   "",
                                   true,
                                   defaults,
                                   "generator/model, parameters as a runtime input",
                                   kRegenerateCommitted,
                                   codegen::Trig::kernel,
                                   // Depth first: list-scheduled, its inverse_dynamics went 333 -> 423 ns
                                   // and forward_dynamics 1143 -> 1389 ns (-O2), benchmarks/RESULTS.md.
                                   codegen::Schedule::size,
                                   {}}));
  headers.push_back(linear_solve_header());
  return headers;
}

}  // namespace flightsim::model
