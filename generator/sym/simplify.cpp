// flightsim::sym - polynomial normal form and the Pythagorean rewrite.
#include "generator/sym/simplify.h"

#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "generator/sym/traversal.h"

namespace flightsim::sym {
namespace {

using Monomial = std::vector<std::pair<std::uint32_t, int>>;  // (atom id, exponent), sorted by atom
using Polynomial = std::map<Monomial, double>;                 // monomial -> coefficient

Monomial multiply(const Monomial& a, const Monomial& b) {
  std::map<std::uint32_t, int> exponents(a.begin(), a.end());
  for (const auto& [atom, exponent] : b) exponents[atom] += exponent;
  Monomial out;
  for (const auto& [atom, exponent] : exponents)
    if (exponent != 0) out.emplace_back(atom, exponent);
  return out;
}

void add_term(Polynomial& p, const Monomial& m, double coefficient) {
  const double sum = (p[m] += coefficient);
  if (sum == 0.0) p.erase(m);
}

Polynomial times(const Polynomial& a, const Polynomial& b) {
  Polynomial out;
  for (const auto& [ma, ca] : a)
    for (const auto& [mb, cb] : b) add_term(out, multiply(ma, mb), ca * cb);
  return out;
}

Polynomial scaled(Polynomial p, double factor) {
  for (auto& [m, c] : p) c *= factor;
  return p;
}

Polynomial atom(ExprId id) { return {{Monomial{{id.value, 1}}, 1.0}}; }

/// Normal forms of every node reachable from `root`, computed children-first in ascending id order
/// (no recursion, so a deep graph cannot overflow the stack); nullopt marks a node whose form grew
/// past the term limit or has such a node below it.
std::optional<Polynomial> normalize(const Graph& graph, ExprId root, std::size_t max_terms) {
  std::vector<std::optional<Polynomial>> form(graph.size());
  for (const ExprId id : reachable_nodes(graph, std::span(&root, 1))) {
    const Node& n = graph.node(id);
    const auto& a = form[n.a.value];
    const auto& b = form[n.b.value];
    std::optional<Polynomial> out;
    switch (n.op) {
      case Op::Constant: out = Polynomial{{Monomial{}, n.payload}}; break;
      case Op::Add:
      case Op::Sub:
        if (!a || !b) break;
        out = *a;
        for (const auto& [m, c] : *b) add_term(*out, m, n.op == Op::Add ? c : -c);
        break;
      case Op::Neg:
        if (a) out = scaled(*a, -1.0);
        break;
      case Op::Mul:
        if (a && b) out = times(*a, *b);
        break;
      case Op::IntPow: {
        const int exponent = static_cast<int>(n.payload);
        if (exponent < 0 || exponent > 4) {
          out = atom(id);
        } else if (a) {
          Polynomial power{{Monomial{}, 1.0}};
          for (int i = 0; i < exponent; ++i) power = times(power, *a);
          out = std::move(power);
        }
        break;
      }
      default: out = atom(id); break;  // symbols, trig, sqrt, division: atoms of the normal form
    }
    if (out && out->size() > max_terms) out.reset();
    form[id.value] = std::move(out);
  }
  return form[root.value];
}

/// Replaces cos(x)^k (k >= 2) by cos(x)^(k-2) (1 - sin(x)^2) wherever sin(x) also occurs, until no
/// such factor is left; like terms then cancel, which is where sin^2 + cos^2 = 1 takes effect.
Polynomial apply_pythagoras(Graph& graph, Polynomial p) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (const auto& [m, c] : p) {
      for (std::size_t k = 0; k < m.size(); ++k) {
        const Node factor = graph.node(ExprId{m[k].first});  // a copy: make() below may grow the node array
        if (factor.op != Op::Cos || m[k].second < 2) continue;
        const ExprId sine = graph.make(Op::Sin, factor.a);
        bool sine_present = false;
        for (const auto& [other, unused] : p)
          for (const auto& [a, e] : other) sine_present = sine_present || a == sine.value;
        if (!sine_present) continue;
        Monomial rest = m;
        rest[k].second -= 2;
        if (rest[k].second == 0) rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
        const double coefficient = c;
        const Monomial original = m;
        p.erase(original);
        add_term(p, rest, coefficient);                                          // c rest * 1
        add_term(p, multiply(rest, Monomial{{sine.value, 2}}), -coefficient);  // - c rest sin^2
        changed = true;
        break;
      }
      if (changed) break;
    }
  }
  return p;
}

ExprId rebuild(Graph& graph, const Polynomial& p) {
  ExprId sum = graph.constant(0.0);
  for (const auto& [m, c] : p) {
    ExprId term = graph.constant(c);
    for (const auto& [a, e] : m) term = graph.make(Op::Mul, term, graph.int_pow(ExprId{a}, e));
    sum = graph.make(Op::Add, sum, term);
  }
  return sum;
}

}  // namespace

std::vector<ExprId> simplify_trig(Graph& graph, std::span<const ExprId> roots, int max_terms) {
  std::vector<ExprId> out;
  out.reserve(roots.size());
  for (const ExprId root : roots) {
    const auto normal = normalize(graph, root, static_cast<std::size_t>(max_terms));
    out.push_back(normal ? rebuild(graph, apply_pythagoras(graph, *normal)) : root);
  }
  return out;
}

}  // namespace flightsim::sym
