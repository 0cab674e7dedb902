// Output does not depend on the order nodes were created in. C++ leaves the evaluation order of
// `a*b - c*d`'s operands unspecified (GCC and clang differ), so the same model code gives the same
// DAG with other ids; canonical operand order, passes and the schedule must follow structure only.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/codegen/cpp_printer.h"
#include "generator/codegen/function_spec.h"
#include "generator/codegen/schedule.h"
#include "generator/sym/differentiate.h"
#include "generator/sym/expr.h"
#include "generator/sym/print.h"
#include "generator/sym/simplify.h"

namespace {

namespace sym = flightsim::sym;
namespace codegen = flightsim::codegen;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

/// Which operand of each pair model code creates first.
enum class First { Left, Right };

/// {left(), right()}, evaluated in the given order.
template <typename Left, typename Right>
std::pair<Expr, Expr> both(First first, Left&& left, Right&& right) {
  if (first == First::Left) {
    const Expr l = left();
    return {l, right()};
  }
  const Expr r = right();
  return {left(), r};
}

struct Function {
  std::vector<Expr> inputs;
  std::vector<Expr> outputs;
};

/// One function of x, y, z with sharing, sin/cos, a derivative and a trig simplification; `first`
/// decides the creation order of symbols and of every pair of operands.
Function build(Graph& g, First first) {
  // Named copies of the pairs the lambdas use: clang 14 cannot capture structured bindings.
  const auto symbols = both(
      first, [&g] { return sym::symbol(g, "x"); }, [&g] { return sym::symbol(g, "z"); });
  const Expr x = symbols.first, z = symbols.second, y = sym::symbol(g, "y");
  const auto products = both(
      first, [&] { return x * y; }, [&] { return z * x; });
  const Expr xy = products.first, zx = products.second;
  const auto trig = both(
      first, [&] { return sym::sin(xy); }, [&] { return sym::cos(zx + y); });
  const Expr s = trig.first, c = trig.second;
  const auto [sum, product] = both(
      first, [&] { return s * 3.0 + c * y; }, [&] { return (xy - zx) * s; });
  const auto [pythagoras, scaled] = both(
      first, [&] { return sym::pow(sym::cos(x), 2) * y + sym::pow(sym::sin(x), 2) * y + z * x + y * sym::sin(x); },
      [&] { return 2.0 * (z + y) * x; });
  const ExprId pythagoras_id = pythagoras.id();
  const Expr simplified(g, sym::simplify_trig(g, std::span(&pythagoras_id, 1))[0]);  // y + z x + y sin x
  const Expr slope(g, sym::derivative(g, (sum * product).id(), x.id()));
  return {{x, y, z}, {xy - zx, sum, product, scaled, simplified, slope}};
}

std::vector<ExprId> ids_of(const std::vector<Expr>& exprs) {
  std::vector<ExprId> ids;
  for (const Expr& e : exprs) ids.push_back(e.id());
  return ids;
}

/// The scheduled body as the emitter spells it: statement order, temp numbers and operand order.
std::string scheduled_text(const Graph& g, const Function& f) {
  const codegen::FunctionSpec spec{
      "f",
      "order independence",
      {codegen::eigen_argument("in", 3, 1, ids_of(f.inputs), "inputs", "-", {"x", "y", "z"})},
      {codegen::eigen_argument("out", static_cast<int>(f.outputs.size()), 1, ids_of(f.outputs), "outputs", "-")}};
  const codegen::Program p = codegen::build_program(g, spec);
  std::string text;
  for (const codegen::Instruction& ins : p.instructions)
    text += "t" + std::to_string(ins.temp) + " = " + codegen::expression_text(p, ins) + "\n";
  for (const codegen::OutputSlot& out : p.outputs)
    text += codegen::element_text(out.element) + " = " + codegen::operand_text(p, out.value) + "\n";
  return text;
}

std::string printed(const Graph& g, const Function& f) {
  std::string text;
  for (const Expr& e : f.outputs) text += sym::to_string(g, e.id()) + "\n";
  return text;
}

}  // namespace

TEST_CASE("Commutative operands are ordered by structure, not by which was created first", "[sym][order]") {
  Graph left_first, right_first;
  const Expr x1 = sym::symbol(left_first, "x"), y1 = sym::symbol(left_first, "y");
  const Expr y2 = sym::symbol(right_first, "y"), x2 = sym::symbol(right_first, "x");
  CHECK(x1.id() != x2.id());  // the premise: other ids for the same symbols
  CHECK(sym::to_string(left_first, (x1 + y1).id()) == sym::to_string(right_first, (x2 + y2).id()));
  CHECK(sym::to_string(left_first, (sym::sin(x1) * y1).id()) == sym::to_string(right_first, (y2 * sym::sin(x2)).id()));
}

TEST_CASE("One function built in two creation orders schedules to the same code", "[sym][order]") {
  Graph left_graph, right_graph;
  const Function left = build(left_graph, First::Left);
  const Function right = build(right_graph, First::Right);
  CHECK(left.inputs[0].id() != right.inputs[0].id());  // the premise: the two graphs number nodes differently
  CHECK(printed(left_graph, left) == printed(right_graph, right));
  const std::string left_code = scheduled_text(left_graph, left);
  INFO("left operands first:\n" << left_code);
  CHECK(left_code == scheduled_text(right_graph, right));
}
