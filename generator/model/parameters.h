// flightsim::model - the model's parameters as expressions: symbols for the parameterized solver,
// constants for a solver with the values baked in (then construction folds them away).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "generator/codegen/emit.h"
#include "generator/codegen/function_spec.h"
#include "generator/sym/matrix.h"
#include "params/params.h"

namespace flightsim::model {

/// The parameters as expressions (MODEL.md "Default parameters" names).
struct ModelParameters {
  sym::Expr n1, m1, n2, m2, h;               ///< m
  sym::Expr gravity;                         ///< m/s² (g0)
  sym::Expr platform_mass;                   ///< kg (m0)
  sym::Matrix3 platform_inertia;             ///< kg·m², about A in the platform frame
  sym::Vector3 center_offset;                ///< m, platform frame (d)
  std::array<sym::Expr, 3> ring_mass;        ///< kg: outer, middle, inner
  std::array<sym::Matrix3, 3> ring_inertia;  ///< kg·m², about C in each ring's frame
  sym::Expr ring_total_mass;                 ///< kg: m_r = outer + middle + inner, the rings' point mass at C
};

/// Parameters as symbols named like the Params<T> fields (`n1`, `platform_inertia_0`, ...), plus
/// the `params` input argument that reads them in generated code.
struct SymbolicParameters {
  ModelParameters values;
  codegen::Argument argument;
};
SymbolicParameters symbolic_parameters(sym::Graph& graph);

/// Parameters as constants: everything that depends only on them folds at construction.
ModelParameters constant_parameters(sym::Graph& graph, const params::Params& params);

/// The Params<T> aggregate and default_params<T>() of the parameterized solver.
codegen::StructSpec params_struct(const params::Params& defaults);

}  // namespace flightsim::model
