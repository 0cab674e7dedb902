// flightsim::model - the model's parameters as expressions: symbols for the parameterized solver,
// constants for a solver with the values baked in (then construction folds them away).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "generator/codegen/emit.h"
#include "generator/codegen/function_spec.h"
#include "generator/sym/matrix.h"
#include "params/params.h"

namespace flightsim::model {

/// A rigid body's inertial parameters: mass (kg), inertia about its mass centre in its own frame
/// (kg·m²) and the mass centre in its own frame (m).
struct BodyParameters {
  sym::Expr mass;
  sym::Matrix3 inertia;
  sym::Vector3 com_offset;
};

/// One ring of the gimbal chain: its axis u_k in its carrier's frame (unit) and its body.
struct RingParameters {
  sym::Vector3 axis;
  BodyParameters body;
};

/// The limits of MODEL.md "Workspace" that workspace_margin checks. Baked values: an optional limit is
/// absent when the file does not state it (decided at generation). Runtime inputs: every optional limit
/// is a Params<T> member and 0, never a valid value of any of them, means "not stated".
struct LimitParameters {
  sym::Expr leg_min, leg_max;                                       ///< m
  std::optional<sym::Expr> base_joint_angle, platform_joint_angle;  ///< rad, in (0, pi)
  std::optional<sym::Expr> leg_diameter;                            ///< m, > 0
  std::optional<sym::Expr> max_condition;                           ///< > 1
  std::array<sym::Vector3, 6> base_hinge_axes;                      ///< n_b,i in B (unit)
  std::array<sym::Vector3, 6> platform_hinge_axes;                  ///< n_p,i in the platform frame (unit)
  bool runtime_inputs;                                              ///< true: the values above are Params<T> symbols
};

/// The parameters as expressions (MODEL.md "General mechanisms").
struct ModelParameters {
  std::array<sym::Vector3, 6> base_hinges;      ///< b_i in B (m)
  std::array<sym::Vector3, 6> platform_hinges;  ///< a_i in the platform frame, origin A (m)
  sym::Expr h;                                  ///< m: home height of A
  sym::Expr gravity;                            ///< m/s² (g0)
  BodyParameters platform;                      ///< com offset c_0 from A
  sym::Vector3 center_offset;                   ///< m, platform frame (d)
  std::vector<RingParameters> rings;            ///< outermost first; com offsets c_k from C
  std::optional<LimitParameters> limits;        ///< absent: a baked file without leg limits
};

/// Parameters of a solver for `ring_count` rings as symbols named like the Params<T> fields (`h`,
/// `platform_inertia_0`, ...), plus the `params` input argument that reads them in generated code.
struct SymbolicParameters {
  ModelParameters values;
  codegen::Argument argument;
};
SymbolicParameters symbolic_parameters(sym::Graph& graph, std::size_t ring_count);

/// Parameters as constants (the rings `params` has): everything that depends only on them folds at
/// construction. A kinematics-only file gives zero masses and inertias (no dynamics is built from them).
ModelParameters constant_parameters(sym::Graph& graph, const params::Params& params);

/// The Params<T> aggregate and default_params<T>() of the parameterized solver for the rings of `defaults`.
codegen::StructSpec params_struct(const params::Params& defaults);

}  // namespace flightsim::model
