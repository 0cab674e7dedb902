// flightsim::sym - elementary rotation matrices.
#include "generator/sym/rotation.h"

namespace flightsim::sym {

Matrix3 rot_x(const Expr& angle) {
  Graph& g = angle.graph();
  const Expr c = cos(angle), s = sin(angle), one = constant(g, 1.0), zero = constant(g, 0.0);
  return Matrix3(g, {one, zero, zero, zero, c, -s, zero, s, c});
}

Matrix3 rot_y(const Expr& angle) {
  Graph& g = angle.graph();
  const Expr c = cos(angle), s = sin(angle), one = constant(g, 1.0), zero = constant(g, 0.0);
  return Matrix3(g, {c, zero, s, zero, one, zero, -s, zero, c});
}

Matrix3 rot_z(const Expr& angle) {
  Graph& g = angle.graph();
  const Expr c = cos(angle), s = sin(angle), one = constant(g, 1.0), zero = constant(g, 0.0);
  return Matrix3(g, {c, -s, zero, s, c, zero, zero, zero, one});
}

Matrix3 rot_axis(const Vector3& u, const Expr& angle) {
  Graph& g = angle.graph();
  const Expr zero = constant(g, 0.0);
  const Matrix3 skew(g, {zero, -u[2], u[1], u[2], zero, -u[0], -u[1], u[0], zero});  // [u]x
  const Expr s = sin(angle), versine = 1.0 - cos(angle);
  return Matrix3::identity(g) + s * skew + versine * (skew * skew);
}

}  // namespace flightsim::sym
