// flightsim::codegen - specs of solve_6x6 and solve_spd_9x9 over symbolic A and b.
#include "generator/codegen/linear_solve_specs.h"

#include <fmt/format.h>

#include "generator/codegen/arguments.h"
#include "generator/sym/linear_solve.h"

namespace flightsim::codegen {
namespace {

struct SymbolicSystem {
  std::vector<sym::ExprId> a;  ///< row-major a<i><j>
  std::vector<sym::ExprId> b;  ///< b<i>
};

/// The solve's own inputs; the 6x6 and 9x9 solves may share a00.. in one graph, as separate functions.
SymbolicSystem symbolic_system(sym::Graph& g, int n) {
  SymbolicSystem s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) s.a.push_back(g.symbol(fmt::format("a{}{}", i, j)));
  for (int i = 0; i < n; ++i) s.b.push_back(g.symbol(fmt::format("b{}", i)));
  return s;
}

FunctionSpec solve_spec(const sym::Graph& g, const SymbolicSystem& system, int n, std::vector<sym::ExprId> x,
                        std::string name, std::string doc) {
  return {std::move(name),
          std::move(doc),
          {eigen_argument("A", n, n, system.a, "system matrix", "-", names_of(g, system.a)),
           eigen_argument("b", n, 1, system.b, "right-hand side", "-", names_of(g, system.b))},
          {eigen_argument("x", n, 1, std::move(x), "solution", "-")},
          {}};
}

}  // namespace

FunctionSpec solve_6x6_spec(sym::Graph& g) {
  const SymbolicSystem system = symbolic_system(g, 6);
  return solve_spec(
      g, system, 6, sym::detail::householder_solve(g, 6, system.a, system.b), "solve_6x6",
      "x with A x = b for a general nonsingular 6x6 A: Householder QR, unrolled; the reflector signs are\n"
      "chosen with copysign, so there is no pivoting branch. Singular A gives non-finite x.");
}

FunctionSpec solve_spd_9x9_spec(sym::Graph& g) {
  const SymbolicSystem system = symbolic_system(g, 9);
  return solve_spec(g, system, 9, sym::detail::ldlt_solve(g, 9, system.a, system.b), "solve_spd_9x9",
                    "x with A x = b for a symmetric positive definite 9x9 A (only the lower triangle is read): LDL^T,\n"
                    "unrolled, no pivoting and no square roots.");
}

}  // namespace flightsim::codegen
