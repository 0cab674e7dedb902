// flightsim::sym - elementary active rotations about the coordinate axes.
#pragma once

#include "generator/sym/matrix.h"

namespace flightsim::sym {

/// Rx(t) = [[1,0,0],[0,c,-s],[0,s,c]]: active rotation by angle t (rad) about X.
Matrix3 rot_x(const Expr& angle);
/// Ry(t) = [[c,0,s],[0,1,0],[-s,0,c]].
Matrix3 rot_y(const Expr& angle);
/// Rz(t) = [[c,-s,0],[s,c,0],[0,0,1]].
Matrix3 rot_z(const Expr& angle);
/// Rotation by `angle` about the unit axis `axis` (Rodrigues): I + sin θ [u]x + (1 − cos θ) [u]x².
/// Precondition: |axis| = 1 (not checked: the entries may be symbols).
Matrix3 rot_axis(const Vector3& axis, const Expr& angle);

}  // namespace flightsim::sym
