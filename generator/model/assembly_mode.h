// flightsim::model - the assembly-mode margin: how far a pose is inside the machine's own assembly
// mode (the forward-kinematics solution the machine is built in), as one branch-free expression.
#pragma once

#include "generator/model/coordinates.h"
#include "generator/model/kinematics.h"
#include "generator/model/parameters.h"

namespace flightsim::model {

/// min(det N(q) / det N(home), min_i l_i,z(q) / l_i,z(home), (R_P e_z)·e_z), where N has the leg lines'
/// Plücker rows (s_i, r_i × s_i) and l_i,z is leg i's rise above its base hinge: positive exactly
/// inside the machine's mode (same side of every parallel singularity as home, every platform hinge
/// above the base plane, platform not turned over), 1 at home. The runtime's twin is
/// ref::assembly_mode_margins. The min is branch-free and errs towards 0 within a few ulps of the
/// border, never across it (assembly_mode.cpp).
sym::Expr assembly_mode_margin(sym::Graph& g, const ModelParameters& p, const Coordinates& c, const Legs& legs);

}  // namespace flightsim::model
