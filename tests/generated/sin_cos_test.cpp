// Accuracy of the branch-free sin_cos kernel of the generated solvers (templates/sin_cos.h.tmpl, here
// through flightsim/default_solver.hpp), in ulp against a higher-precision reference: long double
// sinl/cosl for the double kernel, double std::sin/std::cos for the float kernel. It is called one
// angle at a time and, as the generated functions call it, several angles per sin_cos_each call (on a
// vector unit, lanes of one evaluation: templates/sin_cos_lanes.h.tmpl).
//
// The asserted bound is derived, not fitted (generator/codegen/sin_cos_minimax.py prints each term):
// - range reduction: k pi/2 is subtracted with pi/2 split so that every k * part is exact and the
//   partial remainders are exact sums, so the only errors are the roundings of the small tail terms
//   and of the last part; over the whole claimed range (|x| < 102900 double, < 12867 float) the
//   remainder closest to 0 is 2^-60.5 (double) / 2^-27.8 (float) (found by scanning every k), and the
//   relative error of the reduced argument stays below 0.01 ulp. The low part r_lo is left
//   unnormalised: |r_lo| <= 2 u |r| + 2.8e-30 (double), 3 u |r| + 3.7e-11 (float);
// - the minimax polynomials with rounded coefficients: relative error 1.1e-17 / 1.1e-18 (double sin /
//   cos) and 7.3e-9 / 3.4e-10 (float), i.e. <= 0.13 ulp;
// - evaluation: a first-order running error bound of every rounding in the evaluation (the double
//   polynomials by Estrin's scheme with the leading coefficient added last, the float ones by
//   Horner's, the r_lo terms with cos r = 1 - z/2 + z^2/24 and sin r = r - r z/6), taken pointwise over
//   |r| <= pi/4 (plus the margin of the reduction) and that |r_lo|, including the approximation
//   error: <= 0.67 / 0.61 ulp (double sin / cos) and 0.70 / 0.62 ulp (float);
// - the final addition rounds to nearest: 0.5 ulp; the quadrant fix-up multiplies by 0 and +-1 only.
// Sum: < 1.18 ulp (double), < 1.21 ulp (float); asserted: 1.25 ulp, which leaves 0.04 ulp for the
// second-order terms. It holds with or without FMA contraction; it needs IEEE round-to-nearest and no
// -ffast-math (reassociation would fold the exact-sum steps away).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "flightsim/default_solver.hpp"

namespace {

namespace gen = flightsim::gen_default;

constexpr double kBoundUlp = 1.25;
constexpr double kDenseRange = 1e4;             // ring angles after many turns (issue: |x| up to 1e4 rad)
constexpr double kDoubleClaimedRange = 102900;  // |k| < 2^16
constexpr float kFloatClaimedRange = 12867.0f;  // |k| < 2^13
constexpr long double kHalfPi = 1.570796326794896619231321691639751442L;

/// Spacing of F at |reference| (the ulp the error is measured in); the smallest subnormal below.
template <typename F>
long double ulp_of(long double reference) {
  const long double magnitude = std::fabs(reference);
  if (magnitude < static_cast<long double>(std::numeric_limits<F>::min()))
    return static_cast<long double>(std::numeric_limits<F>::denorm_min());
  int exponent = 0;
  std::frexp(magnitude, &exponent);  // magnitude = m 2^exponent, m in [0.5, 1)
  return std::ldexp(1.0L, exponent - std::numeric_limits<F>::digits);
}

long double reference_sin(double x) { return std::sin(static_cast<long double>(x)); }
long double reference_cos(double x) { return std::cos(static_cast<long double>(x)); }
long double reference_sin(float x) { return std::sin(static_cast<double>(x)); }
long double reference_cos(float x) { return std::cos(static_cast<double>(x)); }

template <typename F>
struct WorstError {
  double ulp = 0.0;
  F at = F(0);
  const char* which = "";
  long samples = 0;

  void add(F x, const gen::SinCos<F>& sc) {
    check(x, sc.sin, reference_sin(x), "sin");
    check(x, sc.cos, reference_cos(x), "cos");
    ++samples;
  }
  void check(F x, F value, long double reference, const char* name) {
    const double error =
        static_cast<double>(std::fabs(static_cast<long double>(value) - reference) / ulp_of<F>(reference));
    if (!(error <= ulp)) {  // also records NaN
      ulp = error;
      at = x;
      which = name;
    }
  }
  std::string describe() const {
    std::ostringstream out;
    out.precision(std::numeric_limits<F>::max_digits10);
    out << "max error " << ulp << " ulp (" << which << " at x = " << at << ") over " << samples << " arguments";
    return out.str();
  }
};

/// Angles per call: 1 is sin_cos per angle, the others sin_cos_each (what the generated functions
/// call; on a vector unit, the 4- and 8-lane overloads of sin_cos_lanes.h.tmpl).
constexpr std::size_t kAnglesPerCall[] = {1, 3, 4, 6, 8};

/// arguments[i .. i + n - 1] through one sin_cos_each call of n = 3, 4, 6 or 8 angles.
template <typename F>
void add_each(WorstError<F>& worst, const std::vector<F>& a, std::size_t i, std::size_t n) {
  const auto check = [&](const auto& each) {
    for (std::size_t k = 0; k < n; ++k) worst.add(a[i + k], each.angle[k]);
  };
  if (n == 3) check(gen::sin_cos_each(a[i], a[i + 1], a[i + 2]));
  if (n == 4) check(gen::sin_cos_each(a[i], a[i + 1], a[i + 2], a[i + 3]));
  if (n == 6) check(gen::sin_cos_each(a[i], a[i + 1], a[i + 2], a[i + 3], a[i + 4], a[i + 5]));
  if (n == 8) check(gen::sin_cos_each(a[i], a[i + 1], a[i + 2], a[i + 3], a[i + 4], a[i + 5], a[i + 6], a[i + 7]));
}

template <typename F>
WorstError<F> worst_error(const std::vector<F>& arguments, std::size_t per_call) {
  WorstError<F> worst;
  std::size_t i = 0;
  if (per_call > 1)
    for (; i + per_call <= arguments.size(); i += per_call) add_each(worst, arguments, i, per_call);
  for (; i < arguments.size(); ++i) worst.add(arguments[i], gen::sin_cos(arguments[i]));
  return worst;
}

/// x and its `steps` neighbours on each side.
template <typename F>
void add_with_neighbours(std::vector<F>& arguments, F x, int steps) {
  F below = x, above = x;
  arguments.push_back(x);
  for (int i = 0; i < steps; ++i) {
    below = std::nextafter(below, -std::numeric_limits<F>::infinity());
    above = std::nextafter(above, std::numeric_limits<F>::infinity());
    arguments.push_back(below);
    arguments.push_back(above);
  }
}

template <typename F>
std::vector<F> sample_range(F range, long dense_samples) {
  std::vector<F> arguments;
  // Dense: an even grid over [-1e4, 1e4] and random arguments over the whole claimed range.
  for (long i = 0; i <= dense_samples; ++i)
    arguments.push_back(
        static_cast<F>(-kDenseRange + 2.0 * kDenseRange * static_cast<double>(i) / static_cast<double>(dense_samples)));
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> anywhere(-static_cast<double>(range), static_cast<double>(range));
  for (long i = 0; i < dense_samples; ++i) arguments.push_back(static_cast<F>(anywhere(rng)));
  // Near every multiple of pi/2 (sin or cos near 0, where a weak reduction shows) and near every odd
  // multiple of pi/4 (where the quadrant switches and |r| is largest).
  const long k_max = static_cast<long>(static_cast<long double>(range) / kHalfPi);
  for (long k = -k_max; k <= k_max; ++k) {
    add_with_neighbours(arguments, static_cast<F>(static_cast<long double>(k) * kHalfPi), 3);
    add_with_neighbours(arguments, static_cast<F>((static_cast<long double>(k) + 0.5L) * kHalfPi), 2);
  }
  // Zero, subnormals, the smallest normals and small arguments.
  for (const F x : {F(0), std::numeric_limits<F>::denorm_min(), std::numeric_limits<F>::min() / F(3),
                    std::numeric_limits<F>::min(), F(1e-20), F(1e-8), F(1e-4)}) {
    add_with_neighbours(arguments, x, 2);
    add_with_neighbours(arguments, -x, 2);
  }
  for (const F x : {range, -range}) add_with_neighbours(arguments, x, 2);
  return arguments;
}

}  // namespace

TEST_CASE("sin_cos (double) is within its derived ulp bound over the whole range") {
  const std::vector<double> arguments = sample_range(kDoubleClaimedRange, 1000000);
  for (const std::size_t per_call : kAnglesPerCall) {
    const WorstError<double> worst = worst_error(arguments, per_call);
    WARN("double, " << per_call << " per call: " << worst.describe());
    CHECK(worst.ulp <= kBoundUlp);
  }
}

TEST_CASE("sin_cos (float) is within its derived ulp bound over the whole range") {
  const std::vector<float> arguments = sample_range(kFloatClaimedRange, 1000000);
  for (const std::size_t per_call : kAnglesPerCall) {
    const WorstError<float> worst = worst_error(arguments, per_call);
    WARN("float, " << per_call << " per call: " << worst.describe());
    CHECK(worst.ulp <= kBoundUlp);
  }
}

#ifdef EIGEN_VECTORIZE
// On this vector unit the tests above measure the lanes overloads, not the per-angle fallback.
static_assert(std::is_same<decltype(gen::sin_cos_each(1.0, 2.0, 3.0)), gen::SinCosEach<double, 4>>::value,
              "sin_cos_each of doubles runs on lanes");
static_assert(std::is_same<decltype(gen::sin_cos_each(1.0f, 2.0f)), gen::SinCosEach<float, 4>>::value,
              "sin_cos_each of floats runs on lanes");
static_assert(std::is_same<decltype(gen::sin_cos_each(1.0, 2.0, 3.0, 4.0, 5.0)), gen::SinCosEach<double, 8>>::value,
              "sin_cos_each of five to eight doubles runs on eight lanes");
#endif

TEST_CASE("sin_cos_each gives each angle its sin_cos; on lanes, the unused ones repeat the first") {
  const auto each = gen::sin_cos_each(0.5, -2.0, 7.0);
  const double angles[] = {0.5, -2.0, 7.0};
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(each.angle[k].sin == gen::sin_cos(angles[k]).sin);
    CHECK(each.angle[k].cos == gen::sin_cos(angles[k]).cos);
  }
#ifdef EIGEN_VECTORIZE
  CHECK(each.angle[3].sin == each.angle[0].sin);
  CHECK(each.angle[3].cos == each.angle[0].cos);
#endif
}

TEST_CASE("sin_cos keeps sin and cos consistent with the identities it relies on") {
  // Exact zeros and the sign pattern of the four quadrants at the multiples of pi/2 closest to k pi/2.
  const gen::SinCos<double> zero = gen::sin_cos(0.0);
  CHECK(zero.sin == 0.0);
  CHECK(zero.cos == 1.0);
  // Every k of the kernel's range (|k| < 2^16 in double, 2^13 in float), negative ones included: the
  // quadrant comes from k mod 2 and k mod 4, found by rounding to multiples of 2 and 4.
  const auto quadrant_pattern_holds = [](auto x, int k) {
    constexpr long kRoundedSin[4] = {0, 1, 0, -1};  // sin and cos of k pi/2 for k mod 4 = 0 .. 3
    constexpr long kRoundedCos[4] = {1, 0, -1, 0};
    const auto sc = gen::sin_cos(x);
    const int quadrant = ((k % 4) + 4) % 4;
    return std::lround(sc.sin) == kRoundedSin[quadrant] && std::lround(sc.cos) == kRoundedCos[quadrant];
  };
  int wrong_double = 0;
  int wrong_float = 0;
  for (int k = -65535; k <= 65535; ++k) {
    const long double x = static_cast<long double>(k) * kHalfPi;
    wrong_double += quadrant_pattern_holds(static_cast<double>(x), k) ? 0 : 1;
    if (k > -8192 && k < 8192) wrong_float += quadrant_pattern_holds(static_cast<float>(x), k) ? 0 : 1;
  }
  CHECK(wrong_double == 0);
  CHECK(wrong_float == 0);
}

TEST_CASE("sin_cos propagates NaN and gives NaN for infinite arguments, like std::sin") {
  for (const double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    const gen::SinCos<double> sc = gen::sin_cos(x);
    CHECK(std::isnan(sc.sin));
    CHECK(std::isnan(sc.cos));
    const gen::SinCos<float> scf = gen::sin_cos(static_cast<float>(x));
    CHECK(std::isnan(scf.sin));
    CHECK(std::isnan(scf.cos));
  }
}
