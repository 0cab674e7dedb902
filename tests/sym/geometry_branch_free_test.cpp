// sym/branch_free and sym/geometry_branch_free evaluated by the graph interpreter: exact selections,
// angles against acos, segment distances against a direct minimisation, and the residual of the fixed
// Jacobi sweeps at the scaled leg Jacobians of the default machine's workspace.
#include "generator/sym/geometry_branch_free.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "generator/sym/branch_free.h"
#include "generator/sym/evaluate.h"
#include "runtime/reference/reference.h"
#include "support/compare.h"

namespace flightsim::sym {
namespace {

constexpr double kU = std::numeric_limits<double>::epsilon() / 2;  // unit roundoff of double

/// Three symbols and their bindings for a numeric vector.
struct SymbolicVector {
  Vector3 v;
  Bindings bindings;
};
SymbolicVector bound_vector(Graph& g, const std::string& name, const Eigen::Vector3d& value) {
  SymbolicVector out{Vector3(g), {}};
  for (int k = 0; k < 3; ++k) {
    out.v.set(k, symbol(g, name + std::to_string(k)));
    out.bindings[out.v[k].id()] = value[k];
  }
  return out;
}

double value_of(const Graph& g, const Expr& e, const Bindings& b) {
  const ExprId root = e.id();
  return evaluate(g, std::span<const ExprId>(&root, 1), b)[0];
}

TEST_CASE("branch_free: min, max, clamp and the arg-min return operands exactly, the first of equals") {
  Graph g;
  const Expr a = symbol(g, "a"), b = symbol(g, "b");
  const std::vector<std::pair<double, double>> cases = {{0.1, 0.3},       {0.3, 0.1},    {-2.5, -2.5},    {0.0, -0.0},
                                                        {1e-300, 2e-300}, {-1e300, 7.0}, {0.1 + 0.2, 0.3}};
  for (const auto& [x, y] : cases) {
    const Bindings bind{{a.id(), x}, {b.id(), y}};
    CHECK(value_of(g, min(a, b), bind) == std::min(x, y));
    CHECK(value_of(g, max(a, b), bind) == std::max(x, y));
    CHECK(value_of(g, clamp(a, constant(g, 0.0), constant(g, 1.0)), bind) == std::clamp(x, 0.0, 1.0));
  }
  ArgMin smallest(a, 0);
  smallest.offer(b, 1);
  smallest.offer(a, 2);  // equal to the current smallest: the earlier index stays
  for (const auto& [x, y] : cases) {
    const Bindings bind{{a.id(), x}, {b.id(), y}};
    CHECK(value_of(g, smallest.value(), bind) == std::min(x, y));
    // -0 counts as below +0 (copysign sees the sign bit): equal values, so the margin is the same.
    const bool below = y < x || (y == x && std::signbit(y) && !std::signbit(x));
    CHECK(value_of(g, smallest.index(), bind) == (below ? 1.0 : 0.0));
  }
  ArgMin weighted(a, 0);
  weighted.offer(b, 1, symbol(g, "w"));
  CHECK(value_of(g, weighted.index(), {{a.id(), 1.0}, {b.id(), 0.5}, {symbol(g, "w").id(), 0.0}}) == 0.0);
  CHECK(value_of(g, weighted.index(), {{a.id(), 1.0}, {b.id(), 0.5}, {symbol(g, "w").id(), 1.0}}) == 1.0);
}

TEST_CASE("angle_between: acos of the dot product to a few ulps of pi, at 0 and pi too") {
  Graph g;
  Eigen::Vector3d axis(0.3, -0.5, 0.8);
  axis.normalize();
  const Eigen::Vector3d side = axis.unitOrthogonal();
  SymbolicVector u = bound_vector(g, "u", axis), n = bound_vector(g, "n", axis);
  const Expr angle = angle_between(u.v, n.v);
  std::mt19937_64 engine(14);
  std::uniform_real_distribution<double> uniform(0.0, std::numbers::pi);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    // Exact angles at the ends, random ones between, and the vectors rotated by them.
    const double theta = k == 0    ? 0.0
                         : k == 1  ? std::numbers::pi
                         : k < 100 ? std::pow(10.0, -k / 6.0)
                                   : uniform(engine);
    const Eigen::Vector3d rotated = std::cos(theta) * axis + std::sin(theta) * side;
    Bindings b = u.bindings;
    for (int i = 0; i < 3; ++i) b[n.v[i].id()] = rotated[i];
    // The vectors themselves carry ~1 ulp per entry, so the angle is defined to ~2u; the half-angle
    // steps and the series add a few ulps of pi at most.
    const double error = std::abs(value_of(g, angle, b) - theta);
    worst = std::max(worst, error);
    REQUIRE(error <= 16 * kU * std::numbers::pi);
  }
  std::cout << "[geometry_branch_free] angle_between worst error " << worst << " rad\n";
}

/// Distance between segments by golden-section search over s of the exact inner minimum over t (the
/// squared distance is convex in (s, t), so its partial minimum over t is convex in s).
double segment_distance_direct(const Eigen::Vector3d& p, const Eigen::Vector3d& u, const Eigen::Vector3d& q,
                               const Eigen::Vector3d& v) {
  const auto inner = [&](double s) {
    const Eigen::Vector3d x = p + s * u;
    const double t = std::clamp((x - q).dot(v) / v.squaredNorm(), 0.0, 1.0);
    return (x - q - t * v).norm();
  };
  double lo = 0, hi = 1;
  const double r = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 200; ++k) {
    const double a = hi - r * (hi - lo), b = lo + r * (hi - lo);
    (inner(a) < inner(b) ? hi : lo) = inner(a) < inner(b) ? b : a;
  }
  return std::min({inner(lo), inner(0.0), inner(1.0)});
}

TEST_CASE("segment_distance_squared: the distance of two segments, crossing, skew, parallel and touching") {
  Graph g;
  SymbolicVector p = bound_vector(g, "p", Eigen::Vector3d::Zero()), u = bound_vector(g, "u", Eigen::Vector3d::Zero()),
                 q = bound_vector(g, "q", Eigen::Vector3d::Zero()), v = bound_vector(g, "v", Eigen::Vector3d::Zero());
  const Expr distance =
      sqrt(segment_distance_squared(p.v, u.v, 1.0 / squared_norm(u.v), q.v, v.v, 1.0 / squared_norm(v.v)));
  std::mt19937_64 engine(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto random_vector = [&] { return Eigen::Vector3d(normal(engine), normal(engine), normal(engine)); };
  double worst = 0;
  for (int k = 0; k < 1500; ++k) {
    Eigen::Vector3d pp = random_vector(), uu = random_vector(), qq = random_vector(), vv = random_vector();
    if (k % 5 == 1) vv = -0.7 * uu;                    // parallel (antiparallel), any offset
    if (k % 5 == 2) vv = uu + 1e-9 * random_vector();  // nearly parallel
    if (k % 5 == 3) qq = pp + 0.5 * uu;                // touching: q on the first segment
    Bindings b;
    for (const auto& [sym, value] : {std::pair{&p, pp}, {&u, uu}, {&q, qq}, {&v, vv}})
      for (int i = 0; i < 3; ++i) b[sym->v[i].id()] = value[i];
    const double expected = segment_distance_direct(pp, uu, qq, vv);
    const double actual = value_of(g, distance, b);
    // The golden-section search is converged to rounding; the candidates' distances carry a few ulps of
    // the coordinates' size, a touching pair the square root of that (d^2 ~ u |x|^2). Lines too close to
    // parallel for u |u|^2 |v|^2 to resolve their determinant (sin < 1e-6 here) lose the stationary pair;
    // the end-point candidates then lie within the valley's spread along the segments, |u| sin.
    const double scale = pp.norm() + uu.norm() + qq.norm() + vv.norm();
    const double sine = uu.cross(vv).norm() / (uu.norm() * vv.norm());
    const double tolerance = 64 * kU * scale + (k % 5 == 3 ? std::sqrt(64 * kU) * scale : 0.0) +
                             (sine < 1e-6 ? std::max(uu.norm(), vv.norm()) * sine : 0.0);
    worst = std::max(worst, std::abs(actual - expected) / scale);
    INFO("case " << k << ": expected " << expected << ", got " << actual);
    REQUIRE(std::abs(actual - expected) <= tolerance);
  }
  std::cout << "[geometry_branch_free] segment distance worst relative error " << worst << "\n";
}

/// The scaled twist Jacobian of MODEL.md's homogeneous condition number, computed directly.
Eigen::Matrix<double, 6, 6> scaled_twist_jacobian(const ref::Mechanism& m, const params::Vec6& pose) {
  const Eigen::Matrix3d rotation = ref::platform_rotation(pose);
  const Eigen::Vector3d position(pose[0], pose[1], m.h + pose[2]);
  double length = 0;
  for (const auto& a : m.platform_hinges) length += a.norm() / 6;
  Eigen::Matrix<double, 6, 6> j;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d arm = rotation * m.platform_hinges[static_cast<std::size_t>(i)];
    const Eigen::Vector3d s = (position + arm - m.base_hinges[static_cast<std::size_t>(i)]).normalized();
    j.row(i) << s.transpose(), arm.cross(s).transpose() / length;
  }
  return j;
}

TEST_CASE("orthogonalised_rows: kJacobiSweeps sweeps leave a residual at rounding level over the workspace") {
  Graph g;
  Matrix<6, 6> m(g);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) m.set(i, k, symbol(g, "m" + std::to_string(6 * i + k)));
  const Matrix<6, 6> rows = orthogonalised_rows(m);
  const Expr inverse_kappa = inverse_condition(m);
  std::vector<ExprId> roots(rows.ids().begin(), rows.ids().end());
  roots.push_back(inverse_kappa.id());
  const ref::Mechanism machine = ref::mechanism_of(params::default_params());
  std::mt19937_64 engine(33);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_residual = 0, worst_kappa = 0;
  for (int k = 0; k < 300; ++k) {
    params::Vec6 pose;  // beyond the leg limits' workspace (|q1..3| <= 0.6 m, |q4..6| <= 1.2 rad)
    for (int j = 0; j < 6; ++j) pose[j] = (j < 3 ? 0.6 : 1.2) * unit(engine);
    const Eigen::Matrix<double, 6, 6> jacobian = scaled_twist_jacobian(machine, pose);
    Bindings b;
    for (int i = 0; i < 36; ++i) b[m.ids()[static_cast<std::size_t>(i)]] = jacobian(i / 6, i % 6);
    const std::vector<double> values = evaluate(g, roots, b);
    Eigen::Matrix<double, 6, 6> out;
    for (int i = 0; i < 36; ++i) out(i / 6, i % 6) = values[static_cast<std::size_t>(i)];
    // Residual: the largest cosine between two rows (0 for orthogonal rows).
    double residual = 0;
    for (int a = 0; a < 6; ++a)
      for (int c = a + 1; c < 6; ++c)
        residual = std::max(residual, std::abs(out.row(a).dot(out.row(c))) / (out.row(a).norm() * out.row(c).norm()));
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(jacobian);
    const double kappa = svd.singularValues()(0) / svd.singularValues()(5);
    INFO("pose " << pose.transpose() << ", kappa " << kappa);
    // Rounding level: a few units of u per rotation a row takes part in (5 per sweep), times kappa for the
    // cosine of rows whose norms differ by kappa.
    REQUIRE(residual <= 64 * kU * kappa);
    const double kappa_error = std::abs(values.back() * kappa - 1.0);
    REQUIRE(kappa_error <= 256 * kU * kappa);
    worst_residual = std::max(worst_residual, residual / kappa);
    worst_kappa = std::max(worst_kappa, kappa_error / kappa);
  }
  std::cout << "[geometry_branch_free] Jacobi residual / kappa worst " << worst_residual
            << ", relative error of 1/kappa / kappa worst " << worst_kappa << "\n";
}

}  // namespace
}  // namespace flightsim::sym
