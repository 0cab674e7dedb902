// flightsim::sym - angle, segment distance and conditioning from arithmetic and sqrt alone.
#include "generator/sym/geometry_branch_free.h"

#include <array>

#include "generator/sym/branch_free.h"

namespace flightsim::sym {
namespace {

Expr abs(const Expr& x) { return copysign(x, constant(x.graph(), 1.0)); }

/// The coefficients (2k)! / (4^k (k!)^2 (2k + 1)) of x^(2k+1) in the arcsine series.
std::array<double, kArcsineTerms> arcsine_coefficients() {
  std::array<double, kArcsineTerms> c{};
  double central = 1.0;  // (2k)! / (4^k (k!)^2), built by its ratio (2k - 1) / (2k)
  for (int k = 0; k < kArcsineTerms; ++k) {
    if (k > 0) central *= (2.0 * k - 1.0) / (2.0 * k);
    c[static_cast<std::size_t>(k)] = central / (2.0 * k + 1.0);
  }
  return c;
}

Vector<6> row(const Matrix<6, 6>& m, int i) {
  Vector<6> r(m.graph());
  for (int k = 0; k < 6; ++k) r.set(k, m(i, k));
  return r;
}

}  // namespace

Expr angle_between(const Vector3& u, const Vector3& n) {
  Expr sine = 0.5 * norm(u - n), cosine = 0.5 * norm(u + n);  // of the half angle, both accurate
  for (int step = 1; step < kAngleHalvings; ++step) {
    cosine = sqrt(0.5 * (1.0 + cosine));  // cos(x / 2) for cos x >= 0: no cancellation
    sine = sine / (2.0 * cosine);         // sin(x / 2) = sin x / (2 cos(x / 2))
  }
  const auto c = arcsine_coefficients();
  const Expr x2 = square(sine);
  Expr series = constant(u.graph(), c.back());
  for (int k = kArcsineTerms - 2; k >= 0; --k) series = c[static_cast<std::size_t>(k)] + x2 * series;
  return (1 << kAngleHalvings) * (sine * series);
}

Expr segment_distance_squared(const Vector3& p, const Vector3& u, const Expr& inv_uu, const Vector3& q,
                              const Vector3& v, const Expr& inv_vv) {
  Graph& g = p.graph();
  const Expr zero = constant(g, 0.0), one = constant(g, 1.0);
  const Vector3 w = p - q;  // pair (s, t): p + s u - (q + t v) = w + s u - t v
  const Expr uu = squared_norm(u), vv = squared_norm(v), uv = dot(u, v), uw = dot(u, w), vw = dot(v, w);
  const auto gap = [&](const Expr& s, const Expr& t) { return squared_norm(w + s * u - t * v); };
  // The lines' stationary pair; where they are (nearly) parallel the clamped denominator keeps it finite,
  // any finite clamped pair being a valid candidate.
  const Expr inv_det = 1.0 / max(uu * vv - square(uv), constant(g, 1e-30));
  Expr best = gap(clamp((uv * vw - vv * uw) * inv_det, zero, one), clamp((uu * vw - uv * uw) * inv_det, zero, one));
  best = min(best, gap(zero, clamp(vw * inv_vv, zero, one)));        // p onto [q, q + v]
  best = min(best, gap(one, clamp((vw + uv) * inv_vv, zero, one)));  // p + u onto [q, q + v]
  best = min(best, gap(clamp(-uw * inv_uu, zero, one), zero));       // q onto [p, p + u]
  best = min(best, gap(clamp((uv - uw) * inv_uu, zero, one), one));  // q + v onto [p, p + u]
  return best;
}

Matrix<6, 6> orthogonalised_rows(const Matrix<6, 6>& m) {
  Graph& g = m.graph();
  std::array<Vector<6>, 6> rows{row(m, 0), row(m, 1), row(m, 2), row(m, 3), row(m, 4), row(m, 5)};
  const Expr one = constant(g, 1.0);
  for (int sweep = 0; sweep < kJacobiSweeps; ++sweep) {
    std::array<Expr, 6> norm2{squared_norm(rows[0]), squared_norm(rows[1]), squared_norm(rows[2]),
                              squared_norm(rows[3]), squared_norm(rows[4]), squared_norm(rows[5])};
    for (std::size_t a = 0; a < 6; ++a) {
      for (std::size_t b = a + 1; b < 6; ++b) {
        // The rotation that makes rows a and b orthogonal, the smaller of the two (|angle| <= pi/4):
        // t = tan(angle) = 2 g sign(d) / (|d| + sqrt(d^2 + 4 g^2)); the tiny term keeps 0/0 (already
        // orthogonal rows of equal norms) at t = 0 and is below rounding otherwise.
        const Expr gamma = dot(rows[a], rows[b]), d = norm2[b] - norm2[a];
        const Expr t = 2.0 * gamma * copysign(one, d) / (abs(d) + sqrt(square(d) + 4.0 * square(gamma)) + 1e-30);
        const Expr cosine = 1.0 / sqrt(1.0 + square(t)), sine = cosine * t;
        const Vector<6> ra = cosine * rows[a] - sine * rows[b], rb = sine * rows[a] + cosine * rows[b];
        rows[a] = ra;
        rows[b] = rb;
        norm2[a] = norm2[a] - t * gamma;  // |ra|^2 and |rb|^2 without two more dot products
        norm2[b] = norm2[b] + t * gamma;
      }
    }
  }
  Matrix<6, 6> out(g);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) out.set(i, k, rows[static_cast<std::size_t>(i)][k]);
  return out;
}

Expr inverse_condition(const Matrix<6, 6>& m) {
  const Matrix<6, 6> rows = orthogonalised_rows(m);
  Expr smallest = squared_norm(row(rows, 0)), largest = smallest;
  for (int i = 1; i < 6; ++i) {
    const Expr s = squared_norm(row(rows, i));
    smallest = min(smallest, s);
    largest = max(largest, s);
  }
  return sqrt(smallest / largest);
}

}  // namespace flightsim::sym
