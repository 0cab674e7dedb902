// flightsim::model - the generator's main table: which functions exist, with which inputs and
// outputs, and which header each goes to. Scheduling and emitting them is the caller's job.
#pragma once

#include <string>
#include <vector>

#include "generator/codegen/emit.h"
#include "params/params.h"

namespace flightsim::model {

/// Newton-Raphson steps unrolled in the generated forward_kinematics. From the home pose, every pose
/// with |q1|,|q2| <= 0.1 m, |q3| <= 0.08 m, |q4..q6| <= 0.25 rad converges to 1e-12 m in leg length
/// with the default parameters (tests/crosscheck/forward_kinematics_test.cpp).
inline constexpr int kForwardKinematicsSteps = 5;

/// How to generate one solver header.
struct SolverOptions {
  std::string relative_path;                   ///< e.g. flightsim/solver.hpp
  std::string namespace_name;                  ///< e.g. flightsim::gen
  std::string scalar;                          ///< "" (templated on T), "float" or "double"
  bool parameterized = false;                  ///< true: parameters are a Params<T> input; false: `params` baked in
  params::Params params;                       ///< baked values, or the defaults of Params<T>
  std::string source;                          ///< provenance line for the preamble (no absolute paths)
  std::string regenerate;                      ///< how to regenerate the header (comment text; no absolute paths)
  codegen::Trig trig = codegen::Trig::kernel;  ///< how sin and cos are computed (--trig)
  codegen::Schedule schedule = codegen::Schedule::latency;  ///< the statements' order (--schedule)
  /// --functions: only these rows and the rows they call; empty: every row but the workspace scan
  /// kernels (stroke_margin, geometric_margin, inverse_condition), which are emitted only when named.
  std::vector<std::string> functions;
};

/// The functions of one solver header: every function of INTERFACE.md "Generated solver" (and extras).
codegen::HeaderFunctions solver_header(const SolverOptions& options);

/// The branch-free linear solves as standalone functions (flightsim/linear_solve.hpp).
codegen::HeaderFunctions linear_solve_header();

/// Exactly the headers committed under generated/ (INTERFACE.md): default_solver.hpp, solver.hpp and
/// linear_solve.hpp.
std::vector<codegen::HeaderFunctions> committed_headers();

}  // namespace flightsim::model
