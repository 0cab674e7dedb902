// Construction-time rewrites are sound: random expression trees, built through Graph::make (which
// folds, cancels, reorders and factors) and interpreted, equal the same trees evaluated directly in
// double, within a running rounding-error bound.
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/sym/evaluate.h"
#include "generator/sym/expr.h"
#include "generator/sym/print.h"

namespace {

namespace sym = flightsim::sym;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

constexpr unsigned kSeed = 31337;
constexpr int kTrees = 10000;
constexpr int kMaxDepth = 6;
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon() / 2;
// Both evaluations round every operation (|error| <= u |result|) and the rewrites may reassociate
// (c x + c y -> c (x + y), (c1 x)(c2 y) -> (c1 c2)(x y)), whose rounding is bounded by the same
// absolute-value analysis as the original order. Each side's error is <= the running bound `error`
// below, so the two differ by at most 2x it; a factor of 4 leaves room for the reassociated order.
constexpr double kBoundFactor = 4.0;
// Constants chosen to trigger rewrites: 0, +-1, powers of two, negatives, and one generic value.
constexpr std::array<double, 9> kConstants = {0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.25, 3.0, -1.7};

/// A value computed directly in double, with a bound on its accumulated rounding error.
struct Direct {
  double value = 0;
  double error = 0;
};

/// The same random tree, built in a graph and evaluated directly, with its text for reports.
struct Tree {
  Expr expr;
  Direct direct;
  std::string text;
};

class RandomTrees {
 public:
  RandomTrees(Graph& g, std::mt19937& rng, const std::array<double, 3>& point) : g_(g), rng_(rng), point_(point) {}

  Tree make(int depth) {
    const int kind = depth == 0 ? pick(2) : pick(11);
    if (kind == 0) {  // a symbol
      const int i = pick(3);
      return {sym::symbol(g_, names_[i]), {point_[static_cast<std::size_t>(i)], 0.0}, names_[i]};
    }
    if (kind == 1) {  // a constant
      const double c = kConstants[static_cast<std::size_t>(pick(static_cast<int>(kConstants.size())))];
      return {sym::constant(g_, c), {c, 0.0}, std::to_string(c)};
    }
    const Tree a = make(depth - 1);
    const Tree b = make(depth - 1);
    const double u = kUnitRoundoff;
    const auto binary = [&](Expr e, double value, double error, const char* op) {
      return Tree{e, {value, error + u * std::abs(value)}, "(" + a.text + " " + op + " " + b.text + ")"};
    };
    const Direct& x = a.direct;
    const Direct& y = b.direct;
    switch (kind) {
      case 2:
      case 3: return binary(a.expr + b.expr, x.value + y.value, x.error + y.error, "+");
      case 4: return binary(a.expr - b.expr, x.value - y.value, x.error + y.error, "-");
      case 5:
      case 6:
        return binary(a.expr * b.expr, x.value * y.value,
                      std::abs(x.value) * y.error + std::abs(y.value) * x.error + x.error * y.error, "*");
      case 7: return {-a.expr, {-x.value, x.error}, "-" + a.text};
      case 8: {  // division by a non-zero constant
        const double c = kConstants[1 + static_cast<std::size_t>(pick(static_cast<int>(kConstants.size()) - 1))];
        return {a.expr / c,
                {x.value / c, x.error / std::abs(c) + u * std::abs(x.value / c)},
                a.text + " / " + std::to_string(c)};
      }
      case 9: {  // square, as a product
        const double v = x.value * x.value;
        return {sym::pow(a.expr, 2), {v, 2 * std::abs(x.value) * x.error + x.error * x.error + u * v}, a.text + "^2"};
      }
      default: {  // sin or cos: 1-Lipschitz
        const bool sine = pick(2) == 0;
        const double v = sine ? std::sin(x.value) : std::cos(x.value);
        return {sine ? sym::sin(a.expr) : sym::cos(a.expr), {v, x.error + u}, (sine ? "sin" : "cos") + a.text};
      }
    }
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  Graph& g_;
  std::mt19937& rng_;
  std::array<double, 3> point_;
  std::array<std::string, 3> names_ = {"x", "y", "z"};
};

/// Reports the tree, the graph's view of it, both values and the bound when they differ too much.
void check_same_value(int index, const Tree& tree, double interpreted, const std::array<double, 3>& point) {
  const double bound = kBoundFactor * tree.direct.error + std::numeric_limits<double>::min();
  const Graph& g = tree.expr.graph();
  INFO("tree " << index << " (seed " << kSeed << ") at x=" << point[0] << " y=" << point[1] << " z=" << point[2]
               << "\n  tree  " << tree.text << "\n  graph " << sym::to_string(g, tree.expr.id()) << "\n  direct "
               << tree.direct.value << ", interpreted " << interpreted << ", difference "
               << std::abs(interpreted - tree.direct.value) << " > bound " << bound);
  CHECK(std::abs(interpreted - tree.direct.value) <= bound);
}

}  // namespace

TEST_CASE("Construction-time rewrites preserve the value of random expressions", "[sym]") {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  for (int k = 0; k < kTrees; ++k) {
    const std::array<double, 3> point = {coordinate(rng), coordinate(rng), coordinate(rng)};
    Graph g;
    RandomTrees trees(g, rng, point);
    const Tree tree = trees.make(1 + k % kMaxDepth);
    sym::Bindings at;
    for (const char* name : {"x", "y", "z"}) {
      ExprId id;
      if (g.find_symbol(name, id)) at[id] = point[static_cast<std::size_t>(name[0] - 'x')];
    }
    const ExprId root = tree.expr.id();
    check_same_value(k, tree, sym::evaluate(g, std::span(&root, 1), at)[0], point);
  }
}
