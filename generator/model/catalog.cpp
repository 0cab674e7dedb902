// flightsim::model - building the function specs of the catalog and emitting them.
#include "generator/model/catalog.h"

#include <fmt/format.h>

#include "generator/model/dynamics.h"
#include "generator/model/kinematics.h"
#include "generator/sym/linear_solve.h"
#include "generator/sym/substitute.h"

namespace flightsim::model {
namespace {

using codegen::Argument;
using codegen::FunctionSpec;
using codegen::eigen_argument;

template <int R, int C>
std::vector<sym::ExprId> ids_of(const sym::Matrix<R, C>& m) {
  return {m.ids().begin(), m.ids().end()};
}

std::vector<std::string> names_of(const sym::Graph& g, const std::vector<sym::ExprId>& symbols) {
  std::vector<std::string> names;
  for (const sym::ExprId id : symbols) names.push_back(g.symbol_name(id));
  return names;
}

/// Input argument whose elements are the given symbols, unpacked under the symbols' names.
template <int N>
Argument input(const char* name, const sym::Vector<N>& symbols, const char* doc, const char* units) {
  const auto ids = ids_of(symbols);
  return eigen_argument(name, N, 1, ids, doc, units, names_of(symbols.graph(), ids));
}

template <int R, int C>
Argument output(const char* name, const sym::Matrix<R, C>& values, const char* doc, const char* units) {
  return eigen_argument(name, R, C, ids_of(values), doc, units);
}

/// Symbols name_1..name_N.
template <int N>
sym::Vector<N> symbol_vector(sym::Graph& g, const char* name) {
  sym::Vector<N> v(g);
  for (int i = 0; i < N; ++i) v.set(i, sym::symbol(g, fmt::format("{}{}", name, i + 1)));
  return v;
}

/// forward_kinematics: kForwardKinematicsSteps Newton steps pose <- pose - J(pose)^-1 (L(pose) - legs),
/// unrolled by substituting each step's pose for the pose symbols of L and J.
sym::Vector<6> newton_forward_kinematics(sym::Graph& g, const Legs& legs_at_q, const sym::Matrix<6, 6>& jacobian,
                                         const Coordinates& c, const sym::Vector<6>& measured,
                                         const sym::Vector<6>& guess) {
  std::vector<sym::ExprId> roots = ids_of(legs_at_q.length);
  const auto jacobian_ids = ids_of(jacobian);
  roots.insert(roots.end(), jacobian_ids.begin(), jacobian_ids.end());
  sym::Vector<6> pose = guess;
  for (int step = 0; step < kForwardKinematicsSteps; ++step) {
    sym::Substitution at_pose;
    for (int i = 0; i < 6; ++i) at_pose.emplace(c.q[i].id(), pose[i].id());
    const auto values = sym::substitute(g, roots, at_pose);
    sym::Vector<6> residual(g);
    sym::Matrix<6, 6> j(g);
    for (int i = 0; i < 6; ++i) {
      residual.set(i, sym::Expr(g, values[static_cast<std::size_t>(i)]) - measured[i]);
      for (int k = 0; k < 6; ++k) j.set(i, k, sym::Expr(g, values[static_cast<std::size_t>(6 + 6 * i + k)]));
    }
    pose = pose - sym::householder_solve(j, residual);
  }
  return pose;
}

/// Every solver function, built in `g` from parameters `p` (symbols or constants).
std::vector<FunctionSpec> solver_functions(sym::Graph& g, const ModelParameters& p) {
  const Coordinates c = make_coordinates(g);
  const sym::Vector<6> pose = platform_part(c.q), pose_rate = platform_part(c.qd), pose_acc = platform_part(c.qdd);
  const Legs legs_at_q = legs(g, p, c);
  const sym::Matrix<6, 6> jacobian = leg_jacobian(legs_at_q, c);
  const sym::Vector<6> rates = sym::time_derivative(legs_at_q.length, c.rates);
  const sym::Vector<6> accelerations = sym::time_derivative(rates, c.rates);
  const sym::Vector<6> measured = symbol_vector<6>(g, "L"), guess = symbol_vector<6>(g, "guess");
  const BodyMotion motion = body_motion(p, c);
  const LegForceSystem system = leg_force_system(p, legs_at_q, motion);
  const sym::Vector<6> forces = sym::householder_solve(system.matrix, system.rhs);
  const sym::Vector3 torques = ring_torques(motion);
  const sym::Vector<9> q_force = generalized_forces(p, c, motion);
  const sym::Matrix<9, 9> mass = sym::jacobian(q_force, c.qdd);
  sym::Substitution at_rest_acc;
  for (int i = 0; i < 9; ++i) at_rest_acc.emplace(c.qdd[i].id(), g.constant(0.0));
  const auto bias_ids = sym::substitute(g, q_force.ids(), at_rest_acc);
  sym::Vector<9> bias(g), actuation(g);
  const sym::Vector<6> leg_force_in = symbol_vector<6>(g, "F");
  const sym::Vector3 ring_torque_in = symbol_vector<3>(g, "M");
  const sym::Vector<6> leg_generalized = jacobian.transpose() * leg_force_in;  // virtual work: J_Lᵀ F
  for (int i = 0; i < 9; ++i) {
    bias.set(i, sym::Expr(g, bias_ids[static_cast<std::size_t>(i)]));
    actuation.set(i, i < 6 ? leg_generalized[i] : ring_torque_in[i - 6]);
  }
  const sym::Vector<9> qdd = sym::ldlt_solve(mass, actuation - bias);
  const sym::Vector<1> e(g, {energy(p, c, motion)});

  const Argument pose_in = input("pose", pose, "platform pose q1..q6 (position of A in B, then X-Y-Z angles)", "m, rad");
  const Argument rate_in = input("pose_rate", pose_rate, "pose rates qd1..qd6", "m/s, rad/s");
  const Argument acc_in = input("pose_acc", pose_acc, "pose accelerations qdd1..qdd6", "m/s^2, rad/s^2");
  const Argument q_in = input("q", c.q, "coordinates q1..q9 (pose, then outer, middle, inner ring angles)", "m, rad");
  const Argument qd_in = input("qd", c.qd, "rates qd1..qd9", "m/s, rad/s");
  const Argument qdd_in = input("qdd", c.qdd, "accelerations qdd1..qdd9", "m/s^2, rad/s^2");
  const Argument f_in = input("F", leg_force_in, "leg forces F1..F6, > 0 pushes the platform away", "N");
  const Argument m_in = input("M", ring_torque_in, "ring motor torques M1..M3", "N m");
  return {
      {"leg_lengths", "Leg lengths L_i = |p + R_P a_i - b_i| (MODEL.md, Kinematics).", {pose_in},
       {output("lengths", legs_at_q.length, "leg lengths L1..L6", "m")}},
      {"leg_jacobian", "Leg Jacobian dL/d(q1..q6), derived symbolically.", {pose_in},
       {output("jacobian", jacobian, "row i: gradient of L_i", "m/m, m/rad")}},
      {"leg_rates", "Leg rates dL/dt, the time derivative of leg_lengths.", {pose_in, rate_in},
       {output("rates", rates, "leg rates Ld1..Ld6", "m/s")}},
      {"leg_accelerations", "Leg accelerations d2L/dt2, the second time derivative of leg_lengths.",
       {pose_in, rate_in, acc_in}, {output("accelerations", accelerations, "Ldd1..Ldd6", "m/s^2")}},
      {"forward_kinematics",
       fmt::format("Pose with the given leg lengths: {} Newton-Raphson steps from `guess`, each a branch-free\n"
                   "Householder solve with the analytic Jacobian. From the home pose (guess = 0) every pose with\n"
                   "|q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..q6| <= 0.25 rad converges to 1e-12 m in leg length\n"
                   "(default parameters). Convergence is not checked here: compare leg_lengths(result) with `legs`.",
                   kForwardKinematicsSteps),
       {input("legs", measured, "measured leg lengths L1..L6", "m"), input("guess", guess, "starting pose", "m, rad")},
       {output("pose", newton_forward_kinematics(g, legs_at_q, jacobian, c, measured, guess), "pose q1..q6", "m, rad")}},
      {"inverse_dynamics",
       "Coupled Newton-Euler inverse dynamics (MODEL.md): leg forces from the 6x6 system of eq. 25 with the\n"
       "rings' reaction (branch-free Householder solve), and ring torques carrying the outboard rings.",
       {q_in, qd_in, qdd_in}, {output("F", forces, "leg forces F1..F6", "N"), output("M", torques, "ring torques M1..M3", "N m")}},
      {"forward_dynamics",
       "Accelerations qdd from M(q) qdd + h(q, qd) = (J_L^T F ; M1, M2, M3) (MODEL.md, Forward dynamics),\n"
       "solved by a branch-free LDL^T factorisation of the mass matrix.",
       {q_in, qd_in, f_in, m_in}, {output("qdd", qdd, "accelerations qdd1..qdd9", "m/s^2, rad/s^2")}},
      {"mass_matrix", "Mass matrix M(q) = dQ/dqdd of the generalised forces (symmetric positive definite).", {q_in},
       {output("mass", mass, "9x9 mass matrix in q coordinates", "kg, kg m, kg m^2")}},
      {"bias_forces", "Velocity and gravity terms h(q, qd) = Q(q, qd, 0).", {q_in, qd_in},
       {output("bias", bias, "h1..h9", "N, N m")}},
      {"energy", "Total energy E (kinetic + potential, MODEL.md power balance).", {q_in, qd_in},
       {output("energy", e, "E", "J")}},
  };
}

/// Not emitted: the leg-force system A, b and the ring torques before the solve, so that the report
/// can compare like with like against tools that hand the solve to a library (benchmarks/RESULTS.md).
FunctionSpec leg_force_system_spec(sym::Graph& g, const ModelParameters& p) {
  const Coordinates c = make_coordinates(g);
  const BodyMotion motion = body_motion(p, c);
  const LegForceSystem system = leg_force_system(p, legs(g, p, c), motion);
  return {"inverse_dynamics_system", "", {input("q", c.q, "", ""), input("qd", c.qd, "", ""), input("qdd", c.qdd, "", "")},
          {output("A", system.matrix, "", ""), output("b", system.rhs, "", ""), output("M", ring_torques(motion), "", "")}};
}

CatalogOutput emit_file(sym::Graph& g, const codegen::FileSpec& file, std::vector<FunctionSpec> specs,
                        const codegen::Templates& templates) {
  CatalogOutput out;
  std::vector<codegen::Program> programs;
  for (const FunctionSpec& spec : specs) {
    programs.push_back(codegen::build_program(g, spec));
    out.report.push_back({file.relative_path, spec.name, programs.back().stats});
  }
  out.files.push_back(codegen::emit_header(file, specs, programs, templates));
  return out;
}

}  // namespace

CatalogOutput generate_solver(const SolverOptions& options, const codegen::Templates& templates) {
  sym::Graph g;
  codegen::FileSpec file{options.relative_path, options.namespace_name, "", options.source, options.scalar, {}};
  std::vector<FunctionSpec> specs;
  if (options.parameterized) {
    const SymbolicParameters symbolic = symbolic_parameters(g);
    specs = solver_functions(g, symbolic.values);
    for (FunctionSpec& spec : specs) spec.inputs.insert(spec.inputs.begin(), symbolic.argument);
    file.description = "9-DOF flight simulator solver; every parameter is a runtime input (Params<T>).";
    file.structs.push_back(params_struct(options.params));
  } else {
    const ModelParameters constants = constant_parameters(g, options.params);
    specs = solver_functions(g, constants);
    file.description = "9-DOF flight simulator solver with its parameters baked in as constants.";
    CatalogOutput out = emit_file(g, file, std::move(specs), templates);
    const FunctionSpec system = leg_force_system_spec(g, constants);
    out.report.push_back({file.relative_path + " (not emitted)", system.name, codegen::build_program(g, system).stats});
    return out;
  }
  return emit_file(g, file, std::move(specs), templates);
}

CatalogOutput generate_linear_solve(const codegen::Templates& templates) {
  sym::Graph g;
  const auto system = [&g](int n) {
    std::vector<sym::ExprId> a, b;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a.push_back(g.symbol(fmt::format("a{}{}", i, j)));
    for (int i = 0; i < n; ++i) b.push_back(g.symbol(fmt::format("b{}", i)));
    return std::pair{a, b};
  };
  const auto [a6, b6] = system(6);
  const auto x6 = sym::detail::householder_solve(g, 6, a6, b6);
  const auto [a9, b9] = system(9);
  const auto x9 = sym::detail::ldlt_solve(g, 9, a9, b9);
  const auto names = [&g](const std::vector<sym::ExprId>& ids) { return names_of(g, ids); };
  std::vector<FunctionSpec> specs{
      {"solve_6x6",
       "x with A x = b for a general nonsingular 6x6 A: Householder QR, unrolled; the reflector signs are\n"
       "chosen with copysign, so there is no pivoting branch. Singular A gives non-finite x.",
       {eigen_argument("A", 6, 6, a6, "system matrix", "-", names(a6)), eigen_argument("b", 6, 1, b6, "right-hand side", "-", names(b6))},
       {eigen_argument("x", 6, 1, x6, "solution", "-")}},
      {"solve_spd_9x9",
       "x with A x = b for a symmetric positive definite 9x9 A (only the lower triangle is read): LDL^T,\n"
       "unrolled, no pivoting and no square roots.",
       {eigen_argument("A", 9, 9, a9, "system matrix", "-", names(a9)), eigen_argument("b", 9, 1, b9, "right-hand side", "-", names(b9))},
       {eigen_argument("x", 9, 1, x9, "solution", "-")}},
  };
  const codegen::FileSpec file{"flightsim/linear_solve.hpp", "flightsim::gen_linear",
                               "Branch-free solves of small dense linear systems (as inlined in the solvers).",
                               "generator/sym/linear_solve.cpp", "", {}};
  return emit_file(g, file, std::move(specs), templates);
}

CatalogOutput generate_committed(const codegen::Templates& templates) {
  const ref::Params defaults = ref::default_params();
  CatalogOutput all;
  const auto append = [&all](CatalogOutput part) {
    all.files.insert(all.files.end(), part.files.begin(), part.files.end());
    all.report.insert(all.report.end(), part.report.begin(), part.report.end());
  };
  append(generate_solver({"flightsim/default_solver.hpp", "flightsim::gen_default", "", false, defaults,
                          "generator/model with the default parameters of MODEL.md"}, templates));
  append(generate_solver({"flightsim/solver.hpp", "flightsim::gen", "", true, defaults,
                          "generator/model, parameters as a runtime input"}, templates));
  append(generate_linear_solve(templates));
  return all;
}

}  // namespace flightsim::model
