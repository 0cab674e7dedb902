// "Small as a DAG, exponential as a tree": node counts of expressions, their derivatives and their
// scheduled programs grow linearly with the nesting depth, and deep chains need no recursion.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/codegen/function_spec.h"
#include "generator/codegen/schedule.h"
#include "generator/sym/differentiate.h"
#include "generator/sym/evaluate.h"
#include "generator/sym/rotation.h"
#include "generator/sym/substitute.h"
#include "generator/sym/traversal.h"

namespace {

namespace sym = flightsim::sym;
namespace codegen = flightsim::codegen;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

// Depths at which counts are sampled; equally spaced, so a linear count has equal increments.
constexpr int kDepths[] = {15, 30, 45, 60};
// A linear count c(k) = alpha k + beta has equal increments over equal steps. Hash-consing can merge a
// few nodes at the start of a chain, so increments may differ by a few percent, never by a factor
// (a quadratic count would double its increment, a tree-like one multiply it by 2^15 or 3^15).
constexpr double kIncrementSpread = 0.05;
// Two nodes per level, so 200000 nested nodes: a recursive walk with even 48-byte frames would need
// ~10 MB of stack, more than the usual 8 MB limit.
constexpr int kDeepChain = 100000;

/// Number of nodes of the expression tree that `root` would be without sharing (as a double: it
/// overflows any integer). Dynamic programming over ascending ids, so linear in the DAG.
double tree_size(const Graph& g, ExprId root) {
  std::vector<double> size(g.size(), 1.0);
  for (const ExprId id : sym::reachable_nodes(g, std::span(&root, 1))) {
    const sym::Node& n = g.node(id);
    const int arity = sym::traits(n.op).arity;
    if (arity >= 1) size[id.value] += size[n.a.value];
    if (arity == 2) size[id.value] += size[n.b.value];
  }
  return size[root.value];
}

std::size_t reachable_count(const Graph& g, const std::vector<ExprId>& roots) {
  return sym::reachable_nodes(g, roots).size();
}

codegen::FunctionSpec spec_of(const std::vector<ExprId>& inputs, const std::vector<ExprId>& outputs, const Graph& g) {
  std::vector<std::string> names;
  for (const ExprId id : inputs) names.push_back(g.symbol_name(id));
  return {"chain",
          "scaling test",
          {codegen::eigen_argument("in", static_cast<int>(inputs.size()), 1, inputs, "inputs", "-", names)},
          {codegen::eigen_argument("out", static_cast<int>(outputs.size()), 1, outputs, "outputs", "-")}};
}

struct Counts {
  double graph = 0;       ///< nodes reachable from the function
  double derivative = 0;  ///< nodes reachable from function and derivative together
  double program = 0;     ///< scheduled instructions of function and derivative
  double tree = 0;        ///< tree size of the function
};

/// Reports all four counts at every depth, then checks that each DAG-side count is linear.
void check_linear_growth(const std::string& what, const std::vector<Counts>& counts) {
  std::string table;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    table += "\n  depth " + std::to_string(kDepths[i]) + ": graph " + std::to_string(counts[i].graph) +
             ", with derivative " + std::to_string(counts[i].derivative) + ", program " +
             std::to_string(counts[i].program) + ", tree " + std::to_string(counts[i].tree);
  }
  INFO(what << table);
  const auto check_one = [&counts](const char* name, double Counts::*field) {
    const double first = counts[1].*field - counts[0].*field;
    for (std::size_t i = 2; i < counts.size(); ++i) {
      const double increment = counts[i].*field - counts[i - 1].*field;
      INFO(name << " increment " << increment << " vs first increment " << first);
      CHECK(first > 0);
      CHECK(std::abs(increment - first) <= kIncrementSpread * first);
    }
  };
  check_one("graph", &Counts::graph);
  check_one("derivative", &Counts::derivative);
  check_one("program", &Counts::program);
}

/// Counts for one depth: the function's roots `f`, their derivative along `seeds`, and the schedule.
Counts measure(Graph& g, const std::vector<ExprId>& inputs, const std::vector<ExprId>& f,
               const std::map<ExprId, ExprId>& seeds) {
  Counts c;
  c.graph = static_cast<double>(reachable_count(g, f));
  c.tree = tree_size(g, f[0]);
  std::vector<ExprId> both = f;
  const std::vector<ExprId> df = sym::directional_derivative(g, f, seeds);
  both.insert(both.end(), df.begin(), df.end());
  c.derivative = static_cast<double>(reachable_count(g, both));
  c.program = static_cast<double>(codegen::build_program(g, spec_of(inputs, both, g)).instructions.size());
  return c;
}

}  // namespace

TEST_CASE("x_{k+1} = x_k x_k + x_k stays linear in depth as a graph, a derivative and a program", "[sym]") {
  std::vector<Counts> counts;
  for (const int depth : kDepths) {
    Graph g;
    const Expr x = sym::symbol(g, "x");
    Expr chain = x;
    for (int k = 1; k < depth; ++k) chain = chain * chain + chain;
    counts.push_back(measure(g, {x.id()}, {chain.id()}, {{x.id(), g.constant(1.0)}}));
  }
  check_linear_growth("repeated squaring", counts);
  CHECK(counts.back().tree >= std::pow(2.0, kDepths[3] - 1));  // as a tree it would not fit in memory
  CHECK(counts.back().graph <= 2.0 * kDepths[3]);              // one power and one sum per level
}

TEST_CASE("Repeated Rx Ry Rz products and their Jacobian stay linear in the number of factors", "[sym]") {
  std::vector<Counts> counts;
  for (const int depth : kDepths) {
    Graph g;
    const Expr a = sym::symbol(g, "a"), b = sym::symbol(g, "b"), c = sym::symbol(g, "c");
    const sym::Matrix3 step = sym::rot_x(a) * sym::rot_y(b) * sym::rot_z(c);
    sym::Matrix3 r = step;
    for (int k = 1; k < depth; ++k) r = r * step;
    const std::vector<ExprId> entries(r.ids().begin(), r.ids().end());
    // Direction (1, 2, 3) in angle space: all three partial derivatives in one JVP.
    counts.push_back(measure(g, {a.id(), b.id(), c.id()}, entries,
                             {{a.id(), g.constant(1.0)}, {b.id(), g.constant(2.0)}, {c.id(), g.constant(3.0)}}));
  }
  check_linear_growth("rotation chain", counts);
  CHECK(counts.back().tree >= std::pow(3.0, kDepths[3] - 1));  // each entry reads three of the previous factor
}

TEST_CASE("A chain 200000 nodes deep is traversed, differentiated, evaluated and scheduled without recursion",
          "[sym]") {
  Graph g;
  const Expr x = sym::symbol(g, "x");
  Expr chain = x;
  for (int k = 0; k < kDeepChain; ++k) chain = sym::sin(chain) + 0.5 * x;
  const ExprId root = chain.id();
  CHECK(sym::reachable_nodes(g, std::span(&root, 1)).size() >= static_cast<std::size_t>(kDeepChain));
  const ExprId derivative = sym::derivative(g, root, x.id());
  const std::vector<ExprId> roots{root, derivative};
  const std::vector<double> values = sym::evaluate(g, roots, {{x.id(), 0.3}});
  CHECK(std::isfinite(values[0]));
  CHECK(std::isfinite(values[1]));
  const auto rebuilt = sym::substitute(g, roots, {{x.id(), sym::symbol(g, "y").id()}});
  CHECK(rebuilt[0] != root);
  const codegen::Program program = codegen::build_program(g, spec_of({x.id()}, roots, g));
  CHECK(program.instructions.size() >= static_cast<std::size_t>(2 * kDeepChain));
}
