// Physical validity checks of parameter values (inertia tensors, hexagon geometry).
#include "params/params_checks.h"

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>

#include "params/hexagon.h"

namespace flightsim::params {

std::string format_number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {

// Principal moments in the order a reader can relate to the file: a diagonal tensor keeps its
// (Ixx, Iyy, Izz) order exactly; otherwise the eigenvalues, ascending.
Eigen::Vector3d principal_moments(const InertiaEntries& e) {
  if (e[3] == 0.0 && e[4] == 0.0 && e[5] == 0.0) return {e[0], e[1], e[2]};
  Eigen::Matrix3d tensor;
  tensor << e[0], e[3], e[4],  //
      e[3], e[1], e[5],        //
      e[4], e[5], e[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(tensor, Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

std::string moments_text(const Eigen::Vector3d& moments) {
  return "principal moments " + format_number(moments[0]) + ", " + format_number(moments[1]) + ", " +
         format_number(moments[2]) + " kg·m²";
}

}  // namespace

std::string inertia_problem(const InertiaEntries& inertia) {
  const Eigen::Vector3d moments = principal_moments(inertia);
  if (moments.minCoeff() <= 0.0) return "not positive definite (" + moments_text(moments) + ")";
  const double slack = kTriangleTolerance * moments.sum();
  for (int a = 0; a < 3; ++a) {
    const double others = moments[(a + 1) % 3] + moments[(a + 2) % 3];
    if (moments[a] > others + slack) {
      return "violates the triangle inequality (" + moments_text(moments) + ": " + format_number(moments[a]) +
             " > " + format_number(others) + ")";
    }
  }
  return {};
}

std::string geometry_problem(double n1, double m1, double n2, double m2, double h) {
  const PlanarHexagon a = platform_hexagon(n1, m1);
  const PlanarHexagon b = base_hexagon(n2, m2);
  // Moment rows are divided by the circumradius so the test does not depend on the length unit.
  const double radius = std::sqrt((n1 * n1 + n1 * m1 + m1 * m1) / 3.0);
  Eigen::Matrix<double, 6, 6> wrenches;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d ai(a[i][0], a[i][1], 0.0);
    const Eigen::Vector3d leg = Eigen::Vector3d(0.0, 0.0, h) + ai - Eigen::Vector3d(b[i][0], b[i][1], 0.0);
    const Eigen::Vector3d s = leg.normalized();
    wrenches.col(i) << s, ai.cross(s) / radius;
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(wrenches);
  const auto& sigma = svd.singularValues();
  const double ratio = sigma[5] / sigma[0];
  if (ratio >= kDegenerateGeometryRatio) return {};
  return "degenerate hexagons: the home pose is singular (leg-wrench singular-value ratio " + format_number(ratio) +
         " < " + format_number(kDegenerateGeometryRatio) + "; e.g. n1·n2 = m1·m2 makes the platform a scaled copy "
         "of the base)";
}

}  // namespace flightsim::params
