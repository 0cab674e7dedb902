// The emitted-code test functions, written with the same sym API the model uses.
#include "codegen/test_functions.h"

#include <string>

#include "generator/sym/differentiate.h"
#include "generator/sym/linear_solve.h"
#include "generator/sym/rotation.h"

namespace flightsim::codegen_test {
namespace {

using sym::Expr;
using sym::ExprId;

template <int R, int C>
std::vector<ExprId> ids_of(const sym::Matrix<R, C>& m) {
  return {m.ids().begin(), m.ids().end()};
}

/// R x C symbols named prefix + row (+ column), as an input argument and as a matrix.
template <int R, int C>
sym::Matrix<R, C> symbols(sym::Graph& g, const std::string& prefix) {
  sym::Matrix<R, C> m(g);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j)
      m.set(i, j, sym::symbol(g, C == 1 ? prefix + std::to_string(i) : prefix + std::to_string(i) + std::to_string(j)));
  return m;
}

template <int R, int C>
codegen::Argument input(const char* name, const sym::Matrix<R, C>& m, const char* doc, const char* units) {
  const std::vector<ExprId> ids = ids_of(m);
  std::vector<std::string> names;
  for (const ExprId id : ids) names.push_back(m.graph().symbol_name(id));
  return codegen::eigen_argument(name, R, C, ids, doc, units, names);
}

template <int R, int C>
codegen::Argument output(const char* name, const sym::Matrix<R, C>& m, const char* doc, const char* units) {
  return codegen::eigen_argument(name, R, C, ids_of(m), doc, units);
}

/// N fresh symbols prefix0.. standing for a call's returned elements.
template <int N>
sym::Vector<N> result_symbols(sym::Graph& g, const std::string& prefix) {
  return symbols<N, 1>(g, prefix);
}

/// A call result (or an argument that is exactly one): the symbols, unpacked under their names.
template <int N>
codegen::Argument result_argument(const char* name, const sym::Vector<N>& elements) {
  return input(name, elements, "", "");
}

}  // namespace

std::vector<codegen::FunctionSpec> test_function_specs(sym::Graph& g) {
  const sym::Vector3 angles = symbols<3, 1>(g, "angle");
  const sym::Vector3 v = symbols<3, 1>(g, "v");
  const sym::Vector3 in3 = symbols<3, 1>(g, "x");
  const sym::Vector<2> in2 = symbols<2, 1>(g, "y");
  const auto a = symbols<kSolveSize, kSolveSize>(g, "a");
  const auto b = symbols<kSolveSize, 1>(g, "b");

  const sym::Matrix3 r = sym::rot_x(angles[0]) * sym::rot_y(angles[1]) * sym::rot_z(angles[2]);
  sym::Vector<9> r_entries(g);
  for (int k = 0; k < 9; ++k) r_entries.set(k, r(k / 3, k % 3));
  const sym::Vector3 shift(g, {sym::constant(g, 0.3), sym::constant(g, -0.2), sym::constant(g, 1.5)});
  const sym::Vector<1> norm(g, {sym::norm(r * v + shift)});
  const Expr x = in3[0], y = in3[1], z = in3[2];
  const sym::Vector3 divisions(g, {x / y, (x - z) / (y * z + 3.0), 1.0 / (x * x + y * y + 0.5)});
  const Expr p = in2[0], q = in2[1];
  const sym::Vector3 powers(g, {sym::pow(p, -1), sym::pow(p, -2) * q, sym::pow(p, -5) + sym::pow(q, -3)});
  const sym::Vector3 signs(g, {sym::copysign(p, q), sym::copysign(sym::constant(g, 1.0), p) * q,
                               sym::copysign(sym::sqrt(p * p + 1.0), p * q)});
  // Calls: `scaled` is called with an input passed by name, then with the previous result, then
  // rotated_norm gets an input by name and an argument built from both results.
  const sym::Vector3 first = result_symbols<3>(g, "first"), second = result_symbols<3>(g, "second");
  const sym::Vector<1> called_norm = result_symbols<1>(g, "called_norm");
  const sym::Vector3 built = first + sym::constant(g, 0.5) * second - v;
  const sym::Vector<1> composed(g, {called_norm[0] + first[0] * second[1]});
  // Two input angles (one sin_cos_each call) beside two computed ones (a sin_cos call each).
  const sym::Vector<1> mixed_angles(g, {sym::sin(angles[0]) * sym::cos(angles[1]) + sym::sin(angles[0] + angles[2]) +
                                        sym::cos(angles[1] * angles[2])});
  const std::vector<codegen::Call> calls{
      {"scaled", {input("v", v, "", "")}, result_argument("first", first)},
      {"scaled", {result_argument("first", first)}, result_argument("second", second)},
      {"rotated_norm",
       {input("angles", angles, "", ""), output("w", built, "", "")},
       result_argument("norm_of_w", called_norm)}};
  return {
      {"rotation_product",
       "Rx(a) Ry(b) Rz(c).",
       {input("angles", angles, "a, b, c", "rad")},
       {output("rotation", r, "the product", "-")}},
      {"rotation_product_jacobian",
       "d vec(Rx Ry Rz) / d(a, b, c), rows in row-major entry order.",
       {input("angles", angles, "a, b, c", "rad")},
       {output("jacobian", sym::jacobian(r_entries, angles), "9x3 Jacobian", "1/rad")}},
      {"rotated_norm",
       "|Rx Ry Rz v + (0.3, -0.2, 1.5)|.",
       {input("angles", angles, "a, b, c", "rad"), input("v", v, "vector", "m")},
       {output("length", norm, "norm", "m")}},
      {"divisions",
       "Quotients of x, y, z.",
       {input("in", in3, "x, y, z (y, z > 0)", "-")},
       {output("quotients", divisions, "three quotients", "-")}},
      {"negative_powers",
       "Negative integer powers.",
       {input("in", in2, "x, y (non-zero)", "-")},
       {output("powers", powers, "x^-1, x^-2 y, x^-5 + y^-3", "-")}},
      {"copysign_ops",
       "Branch-free sign transfers.",
       {input("in", in2, "x, y (non-zero)", "-")},
       {output("signs", signs, "three copysigns", "-")}},
      {"householder_solve",
       "x with A x = b by the unrolled Householder QR.",
       {input("A", a, "system matrix", "-"), input("b", b, "right-hand side", "-")},
       {output("x", sym::householder_solve(a, b), "solution", "-")}},
      {"scaled",
       "(2 v0, 3 v1 + v2, v0 - v2).",
       {input("v", v, "vector", "-")},
       {output("scaled_v", sym::Vector3(g, {v[0] * 2.0, v[1] * 3.0 + v[2], v[0] - v[2]}), "three values", "-")}},
      {"mixed_angles",
       "sin a cos b + sin(a + c) + cos(b c): sin and cos of inputs and of computed angles.",
       {input("angles", angles, "a, b, c", "rad")},
       {output("value", mixed_angles, "one value", "-")}},
      {"composed",
       "Calls of scaled and rotated_norm: |R w| + s1[0] s2[1], w = s1 + s2 / 2 - v, s2 = scaled(s1 = scaled(v)).",
       {input("angles", angles, "a, b, c", "rad"), input("v", v, "vector", "m")},
       {output("value", composed, "one value", "-")},
       calls},
  };
}

codegen::FileSpec test_functions_file() {
  return {"flightsim_test/test_functions.hpp",
          "flightsim::gen_test",
          "Test functions of tests/codegen/emitted_code_test.cpp (not part of the product).",
          "tests/codegen/test_functions.cpp",
          "",
          {},
          "It is rewritten by the build (codegen-test-functions)."};
}

}  // namespace flightsim::codegen_test
