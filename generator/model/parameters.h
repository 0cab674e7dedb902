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

/// One field of the emitted Params<T> struct, in the order of the parameter file.
struct ParameterField {
  std::string name;   ///< C++ field name
  int size;           ///< 1 for a scalar, else a Vec<T, size>
  std::string doc;    ///< including units
};

/// Every field of Params<T>, in file order (INTERFACE.md "Parameter file").
std::vector<ParameterField> parameter_fields();

/// The parameters as expressions (MODEL.md "Default parameters" names).
struct ModelParameters {
  sym::Expr n1, m1, n2, m2, h;               ///< m
  sym::Expr gravity;                         ///< m/s² (g0)
  sym::Expr platform_mass;                   ///< kg (m0)
  sym::Matrix3 platform_inertia;             ///< kg·m², about A in the platform frame
  sym::Vector3 center_offset;                ///< m, platform frame (d)
  std::array<sym::Expr, 3> ring_mass;        ///< kg: outer, middle, inner
  std::array<sym::Matrix3, 3> ring_inertia;  ///< kg·m², about C in each ring's frame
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
