// sym::substitute: baking parameters folds through construction, replacements are simultaneous,
// the rebuild is memoized (linear in the DAG), and folding can surface a constant division by zero.
#include "generator/sym/substitute.h"

#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/sym/check.h"
#include "generator/sym/evaluate.h"
#include "generator/sym/expr.h"
#include "generator/sym/print.h"
#include "generator/sym/traversal.h"

namespace {

namespace sym = flightsim::sym;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

/// Substitutes into one root and reports original, replacement result and expectation together.
void check_substituted(const std::string& what, const Expr& root, const sym::Substitution& map, const Expr& expected) {
  Graph& g = root.graph();
  const ExprId id = root.id();
  const ExprId result = sym::substitute(g, std::span(&id, 1), map)[0];
  INFO(what << "\n  original " << sym::to_string(g, id) << "\n  result   #" << result.value << " "
            << sym::to_string(g, result) << "\n  expected #" << expected.id().value << " "
            << sym::to_string(g, expected.id()));
  CHECK(result == expected.id());
}

}  // namespace

TEST_CASE("Baking h = 1 into h * 0.5 + q gives q + 0.5 as one node", "[sym]") {
  Graph g;
  const Expr h = sym::symbol(g, "h"), q = sym::symbol(g, "q");
  const Expr root = h * 0.5 + q;
  const Expr expected = q + 0.5;
  check_substituted("h -> 1", root, {{h.id(), g.constant(1.0)}}, expected);
  const sym::Node& sum = expected.node();
  CHECK(sum.op == sym::Op::Add);
  CHECK((g.is_constant_value(sum.a, 0.5) || g.is_constant_value(sum.b, 0.5)));
  CHECK((sum.a == q.id() || sum.b == q.id()));
}

TEST_CASE("Baking parameters folds everything that only depends on them", "[sym]") {
  Graph g;
  const Expr p = sym::symbol(g, "p"), x = sym::symbol(g, "x");
  const Expr root = sym::sin(p) * x + sym::pow(sym::cos(p), 2);
  check_substituted("p -> 0", root, {{p.id(), g.constant(0.0)}}, sym::constant(g, 1.0));
  const Expr mass = sym::symbol(g, "m"), length = sym::symbol(g, "l");
  const Expr inertia = mass * sym::pow(length, 2) / 12.0 + x * mass;
  check_substituted("m -> 3, l -> 2", inertia, {{mass.id(), g.constant(3.0)}, {length.id(), g.constant(2.0)}},
                    1.0 + x * 3.0);
}

TEST_CASE("Replacements are simultaneous and may be expressions", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  check_substituted("swap x and y", x - 2.0 * y, {{x.id(), y.id()}, {y.id(), x.id()}}, y - 2.0 * x);
  check_substituted("x -> y + 1", x * x, {{x.id(), (y + 1.0).id()}}, sym::pow(y + 1.0, 2));
  check_substituted("x -> -y under sin", sym::sin(x) * y, {{x.id(), (-y).id()}}, -(sym::sin(y) * y));
}

TEST_CASE("Substituting nothing returns the same roots and adds no nodes", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  const Expr root = sym::sqrt(x * y + 2.0) / sym::cos(x);
  const std::size_t size = g.size();
  check_substituted("no replacements", root, {}, root);
  check_substituted("replacing an unused symbol", root, {{sym::symbol(g, "z").id(), x.id()}}, root);
  CHECK(g.size() == size + 1);  // only the symbol z itself
}

TEST_CASE("Substitution into a deeply shared DAG is linear in its size", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  Expr chain = x;
  for (int k = 0; k < 200; ++k) chain = chain * chain + sym::sin(chain);  // 2^200 paths as a tree
  const ExprId root = chain.id();
  const std::size_t reachable = sym::reachable_nodes(g, std::span(&root, 1)).size();
  const std::size_t before = g.size();
  const ExprId moved = sym::substitute(g, std::span(&root, 1), {{x.id(), y.id()}})[0];
  INFO("reachable " << reachable << ", new nodes " << g.size() - before);
  CHECK(g.size() - before <= reachable);  // each node is rebuilt at most once
  const double original = sym::evaluate(g, std::span(&root, 1), {{x.id(), 0.001}})[0];
  CHECK(sym::evaluate(g, std::span(&moved, 1), {{y.id(), 0.001}})[0] == original);
}

TEST_CASE("A substitution that makes a divisor the constant 0 throws sym::Error", "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), p = sym::symbol(g, "p");
  const ExprId root = (x / (p - 1.0)).id();
  CHECK_THROWS_AS(sym::substitute(g, std::span(&root, 1), {{p.id(), g.constant(1.0)}}), sym::Error);
}
