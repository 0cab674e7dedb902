// sym::Graph: hash-consing, canonical operand order, construction-time identities and folding,
// errors for constant division by zero, and independence of two graphs.
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "generator/sym/check.h"
#include "generator/sym/expr.h"
#include "generator/sym/print.h"

namespace {

using flightsim::sym::Expr;
using flightsim::sym::ExprId;
using flightsim::sym::Graph;
using flightsim::sym::Op;
namespace sym = flightsim::sym;

/// Reports the two expressions (as text and id) and the graph size when they are not one node.
void check_same_node(const std::string& what, const Expr& actual, const Expr& expected) {
  const Graph& g = actual.graph();
  INFO(what << "\n  actual:   #" << actual.id().value << " " << sym::to_string(g, actual.id()) << "\n  expected: #"
            << expected.id().value << " " << sym::to_string(g, expected.id()) << "\n  graph size " << g.size());
  CHECK(actual.same_as(expected));
}

struct Symbols {
  Graph g;
  Expr x = sym::symbol(g, "x");
  Expr y = sym::symbol(g, "y");
  Expr z = sym::symbol(g, "z");
};

}  // namespace

TEST_CASE("Building the same expression twice returns the same node and adds none", "[sym]") {
  Symbols s;
  const auto build = [&s] { return sym::sin(s.x * s.y + s.z) / sym::sqrt(s.x + 2.0) - sym::cos(s.y); };
  const Expr first = build();
  const std::size_t size_after_first = s.g.size();
  const Expr second = build();
  check_same_node("rebuilt expression", second, first);
  CHECK(s.g.size() == size_after_first);
  check_same_node("symbol looked up by name", sym::symbol(s.g, "x"), s.x);
}

TEST_CASE("Commutative operands are put in one canonical order, others are not", "[sym]") {
  Symbols s;
  check_same_node("a + b vs b + a", s.y + s.x, s.x + s.y);
  check_same_node("a * b vs b * a", s.y * s.x, s.x * s.y);
  check_same_node("(x + y) * z vs z * (y + x)", (s.x + s.y) * s.z, s.z * (s.y + s.x));
  CHECK_FALSE((s.x - s.y).same_as(s.y - s.x));
  CHECK_FALSE((s.x / s.y).same_as(s.y / s.x));
  CHECK_FALSE(sym::copysign(s.x, s.y).same_as(sym::copysign(s.y, s.x)));
  const sym::Node sum = (s.y + s.x).node();
  CHECK((s.g.structural_compare(sum.a, sum.b) < 0));  // structure, not ids, decides the order
  const sym::Node scaled = (s.x * 3.0).node();
  CHECK(scaled.a == sym::constant(s.g, 3.0).id());  // a constant factor comes first
}

TEST_CASE("Construction applies the additive and multiplicative identities", "[sym]") {
  Symbols s;
  const Expr zero = sym::constant(s.g, 0.0);
  const Expr one = sym::constant(s.g, 1.0);
  check_same_node("x + 0", s.x + 0.0, s.x);
  check_same_node("0 + x", 0.0 + s.x, s.x);
  check_same_node("x - 0", s.x - 0.0, s.x);
  check_same_node("0 - x", 0.0 - s.x, -s.x);
  check_same_node("x * 1", s.x * 1.0, s.x);
  check_same_node("1 * x", 1.0 * s.x, s.x);
  check_same_node("x * 0", s.x * 0.0, zero);
  check_same_node("0 * (x + y)", 0.0 * (s.x + s.y), zero);
  check_same_node("x * -1", s.x * -1.0, -s.x);
  check_same_node("x - x", s.x - s.x, zero);
  check_same_node("sin(x) - sin(x)", sym::sin(s.x) - sym::sin(s.x), zero);
  check_same_node("-(-x)", -(-s.x), s.x);
  check_same_node("x - (-y)", s.x - (-s.y), s.x + s.y);
  check_same_node("x + (-y)", s.x + (-s.y), s.x - s.y);
  check_same_node("-(x - y)", -(s.x - s.y), s.y - s.x);
  check_same_node("x / 1", s.x / 1.0, s.x);
  check_same_node("x / x", s.x / s.x, one);
  check_same_node("0 / x", 0.0 / s.x, zero);
  check_same_node("x + x", s.x + s.x, 2.0 * s.x);
  check_same_node("cos(-x)", sym::cos(-s.x), sym::cos(s.x));
  check_same_node("sin(-x)", sym::sin(-s.x), -sym::sin(s.x));
  check_same_node("2 (3 x)", 2.0 * (3.0 * s.x), 6.0 * s.x);
}

TEST_CASE("Constant operands fold to one constant node, sin and cos included", "[sym]") {
  Graph g;
  const Expr half = sym::constant(g, 0.5);
  const Expr five_quarters = sym::constant(g, 1.25);
  // Folding uses the same evaluate_op as the interpreter, so the folded node is exactly the constant.
  const auto folded = [&g](double value) { return sym::constant(g, value); };
  check_same_node("2 + 3", sym::constant(g, 2.0) + sym::constant(g, 3.0), folded(5.0));
  check_same_node("0.5 * 1.25 - 4", half * five_quarters - 4.0, folded(0.5 * 1.25 - 4.0));
  check_same_node("sin(0.5)", sym::sin(half), folded(std::sin(0.5)));
  check_same_node("cos(1.25)", sym::cos(five_quarters), folded(std::cos(1.25)));
  check_same_node("sqrt(0.5)", sym::sqrt(half), folded(std::sqrt(0.5)));
  check_same_node("1.25^-3", sym::pow(five_quarters, -3), folded(std::pow(1.25, -3.0)));
  check_same_node("copysign(0.5, -1.25)", sym::copysign(half, -five_quarters), folded(-0.5));
  check_same_node("-0 and +0", sym::constant(g, -0.0), sym::constant(g, 0.0));
  const std::size_t size = g.size();
  check_same_node("sin(0.5) again", sym::sin(half), sym::constant(g, std::sin(0.5)));
  CHECK(g.size() == size);
}

TEST_CASE("Products of equal factors become integer powers", "[sym]") {
  Symbols s;
  const Expr square = s.x * s.x;
  REQUIRE(square.node().op == Op::IntPow);
  CHECK(square.node().payload == 2.0);
  CHECK(square.node().a == s.x.id());
  check_same_node("x * x vs pow(x, 2)", square, sym::pow(s.x, 2));
  check_same_node("x * x * x", square * s.x, sym::pow(s.x, 3));
  check_same_node("x^2 * x^-2", square * sym::pow(s.x, -2), sym::constant(s.g, 1.0));
  check_same_node("(x^2)^3", sym::pow(square, 3), sym::pow(s.x, 6));
  check_same_node("(-x)^2", sym::pow(-s.x, 2), square);
  check_same_node("(-x)^3", sym::pow(-s.x, 3), -sym::pow(s.x, 3));
  check_same_node("x^1", sym::pow(s.x, 1), s.x);
  check_same_node("x^0", sym::pow(s.x, 0), sym::constant(s.g, 1.0));
}

TEST_CASE("Dividing by a constant zero or folding to a non-finite value throws sym::Error", "[sym]") {
  Symbols s;
  const Expr zero = sym::constant(s.g, 0.0);
  CHECK_THROWS_AS(s.x / zero, sym::Error);
  CHECK_THROWS_AS(s.x / 0.0, sym::Error);
  CHECK_THROWS_AS(s.x / (s.y - s.y), sym::Error);  // the divisor becomes 0 at construction
  CHECK_THROWS_AS(zero / zero, sym::Error);
  CHECK_THROWS_AS(1.0 / zero, sym::Error);
  CHECK_THROWS_AS(sym::pow(zero, -2), sym::Error);
  CHECK_THROWS_WITH(s.x / 0.0, Catch::Contains("division by a constant zero"));
  CHECK_THROWS_AS(sym::sqrt(sym::constant(s.g, -1.0)), sym::Error);
  CHECK_THROWS_AS(sym::constant(s.g, 1e300) * 1e300, sym::Error);
  CHECK_THROWS_AS(sym::constant(s.g, std::numeric_limits<double>::infinity()), sym::Error);
  CHECK_THROWS_AS(sym::constant(s.g, std::numeric_limits<double>::quiet_NaN()), sym::Error);
}

TEST_CASE("Every node's operands have smaller ids, so id order is topological", "[sym]") {
  Symbols s;
  Expr e = s.x;
  for (int k = 0; k < 20; ++k) e = sym::sin(e * s.y + s.z) / (sym::cos(e) + 3.0) - sym::pow(e, -k % 4 - 1);
  for (std::uint32_t i = 0; i < s.g.size(); ++i) {
    const sym::Node& n = s.g.node(ExprId{i});
    const int arity = sym::traits(n.op).arity;
    INFO("node #" << i << " op " << sym::traits(n.op).name << " operands #" << n.a.value << ", #" << n.b.value);
    if (arity >= 1) CHECK(n.a.value < i);
    if (arity == 2) CHECK(n.b.value < i);
  }
}

TEST_CASE("Two graphs are independent and their expressions cannot be mixed", "[sym]") {
  Graph first;
  Graph second;
  const Expr a = sym::symbol(first, "a");
  const Expr root = sym::sin(a) * 2.0 + a;
  const std::size_t first_size = first.size();
  const Expr b = sym::symbol(second, "b");
  const Expr other = sym::cos(b) - 1.0;
  CHECK(first.size() == first_size);
  ExprId found;
  CHECK_FALSE(second.find_symbol("a", found));
  CHECK_FALSE(first.find_symbol("b", found));
  CHECK(first.find_symbol("a", found));
  CHECK(found == a.id());
  // Same construction order in a fresh graph gives the same ids: nothing depends on a global counter.
  Graph third;
  const Expr a3 = sym::symbol(third, "a");
  const Expr root3 = sym::sin(a3) * 2.0 + a3;
  CHECK(root3.id() == root.id());
  CHECK(third.size() == first.size());
  CHECK_THROWS_AS(root + other, sym::Error);
  CHECK_THROWS_AS(a * b, sym::Error);
}
