// Physical validity checks of parameter values (inertia tensors, hinge geometry).
#include "params/params_checks.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <Eigen/Dense>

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
      return "violates the triangle inequality (" + moments_text(moments) + ": " + format_number(moments[a]) + " > " +
             format_number(others) + ")";
    }
  }
  return {};
}

std::string home_singularity_problem(const std::array<Point3, 6>& base, const std::array<Point3, 6>& platform,
                                     double h) {
  double length = 0.0;
  for (const Point3& a : platform) length += Eigen::Vector3d(a[0], a[1], a[2]).norm() / 6.0;
  // Moment rows are divided by the characteristic length so the test does not depend on the length unit.
  const double scale = length > 0.0 ? 1.0 / length : 1.0;
  Eigen::Matrix<double, 6, 6> wrenches;
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d a(platform[k][0], platform[k][1], platform[k][2]);
    const Eigen::Vector3d leg = Eigen::Vector3d(0.0, 0.0, h) + a - Eigen::Vector3d(base[k][0], base[k][1], base[k][2]);
    if (!(leg.norm() > 0.0)) return "leg " + std::to_string(i + 1) + " has zero length at home";
    const Eigen::Vector3d s = leg.normalized();
    wrenches.col(i) << s, scale * a.cross(s);
  }
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(wrenches, Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  const double ratio = sigma[5] / sigma[0];
  if (ratio >= kDegenerateGeometryRatio) return {};
  // The null combination of leg wrenches: the legs that take part in it are the dependent ones.
  const Eigen::Matrix<double, 6, 1> combination = svd.matrixV().col(5).cwiseAbs();
  std::string legs;
  for (int i = 0; i < 6; ++i) {
    if (combination[i] < 0.05 * combination.maxCoeff()) continue;
    legs += (legs.empty() ? "" : ", ") + std::to_string(i + 1);
  }
  return "the home pose is singular: the wrenches of legs " + legs +
         " are linearly dependent (leg-wrench "
         "singular-value ratio " +
         format_number(ratio) + " < " + format_number(kDegenerateGeometryRatio) + ")";
}

}  // namespace flightsim::params
