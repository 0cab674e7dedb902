// flightsim::sym - polynomial normal form and the Pythagorean rewrite.
#include "generator/sym/simplify.h"

#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>

#include "generator/sym/traversal.h"

namespace flightsim::sym {
namespace {

using Factor = std::pair<ExprId, int>;  // (atom, exponent)
using Monomial = std::vector<Factor>;   // sorted by the atoms' structural order, no zero exponent

/// Monomials, and so the terms of a polynomial, in structural order, never in id order: the order
/// of the terms decides how `rebuild` associates the sum and in which order coefficients add up.
struct MonomialLess {
  explicit MonomialLess(const Graph& g) : graph(&g) {}
  const Graph* graph;
  bool operator()(const Monomial& a, const Monomial& b) const {
    for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
      if (const auto by_atom = graph->structural_compare(a[k].first, b[k].first); by_atom != 0) return by_atom < 0;
      if (a[k].second != b[k].second) return a[k].second < b[k].second;
    }
    return a.size() < b.size();
  }
};

using Polynomial = std::map<Monomial, double, MonomialLess>;  // monomial -> coefficient

/// Merges the two sorted factor lists, adding the exponents of a common atom.
Monomial multiply(const Graph& graph, const Monomial& a, const Monomial& b) {
  Monomial out;
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    const auto order = graph.structural_compare(i->first, j->first);
    if (order < 0) {
      out.push_back(*i++);
    } else if (order > 0) {
      out.push_back(*j++);
    } else {
      if (i->second + j->second != 0) out.emplace_back(i->first, i->second + j->second);
      ++i;
      ++j;
    }
  }
  out.insert(out.end(), i, a.end());
  out.insert(out.end(), j, b.end());
  return out;
}

void add_term(Polynomial& p, const Monomial& m, double coefficient) {
  const double sum = (p[m] += coefficient);
  if (sum == 0.0) p.erase(m);
}

/// a b, or nullopt as soon as the product has more than `max_terms` monomials: a form past the
/// limit is dropped anyway, and finishing a product of two large forms was most of the pass's time.
std::optional<Polynomial> times(const Graph& graph, const Polynomial& a, const Polynomial& b, std::size_t max_terms) {
  Polynomial out(a.key_comp());
  for (const auto& [ma, ca] : a) {
    for (const auto& [mb, cb] : b) add_term(out, multiply(graph, ma, mb), ca * cb);
    if (out.size() > max_terms) return std::nullopt;
  }
  return out;
}

Polynomial scaled(Polynomial p, double factor) {
  for (auto& [m, c] : p) c *= factor;
  return p;
}

Polynomial monomial(const Graph& graph, Monomial m, double coefficient) {
  Polynomial p(MonomialLess{graph});
  p.emplace(std::move(m), coefficient);
  return p;
}

Polynomial atom(const Graph& graph, ExprId id) { return monomial(graph, Monomial{{id, 1}}, 1.0); }

/// Normal forms of every node reachable from `roots`, computed children-first (post-order)
/// (no recursion, so a deep graph cannot overflow the stack), each once however many roots share it;
/// nullopt marks a node whose form grew past the term limit or has such a node below it. Keyed by
/// node: a table the size of the graph would cost more to clear than the few nodes below the roots.
using NormalForms = std::unordered_map<std::uint32_t, std::optional<Polynomial>>;

NormalForms normalize(const Graph& graph, std::span<const ExprId> roots, std::size_t max_terms) {
  const std::vector<ExprId> order = reachable_nodes(graph, roots);
  NormalForms form;
  form.reserve(order.size());
  const auto form_of = [&form](ExprId id) -> const std::optional<Polynomial>& { return form.at(id.value); };
  for (const ExprId id : order) {
    const Node& n = graph.node(id);
    std::optional<Polynomial> out;
    switch (n.op) {
      case Op::Constant: out = monomial(graph, Monomial{}, n.payload); break;
      case Op::Add:
      case Op::Sub: {
        const auto& a = form_of(n.a);
        const auto& b = form_of(n.b);
        if (!a || !b) break;
        out = *a;
        for (const auto& [m, c] : *b) add_term(*out, m, n.op == Op::Add ? c : -c);
        break;
      }
      case Op::Neg:
        if (const auto& a = form_of(n.a)) out = scaled(*a, -1.0);
        break;
      case Op::Mul: {
        const auto& a = form_of(n.a);
        const auto& b = form_of(n.b);
        if (a && b) out = times(graph, *a, *b, max_terms);
        break;
      }
      case Op::IntPow: {
        const int exponent = static_cast<int>(n.payload);
        if (exponent < 0 || exponent > 4) {
          out = atom(graph, id);
        } else if (const auto& a = form_of(n.a)) {
          out = monomial(graph, Monomial{}, 1.0);
          for (int i = 0; i < exponent && out; ++i) out = times(graph, *out, *a, max_terms);
        }
        break;
      }
      case Op::Symbol:  // symbols, trig, sqrt, division: atoms of the normal form
      case Op::Div:
      case Op::Sqrt:
      case Op::Sin:
      case Op::Cos:
      case Op::CopySign: out = atom(graph, id); break;
    }
    if (out && out->size() > max_terms) out.reset();
    form.emplace(id.value, std::move(out));
  }
  return form;
}

/// Replaces cos(x)^k (k >= 2) by cos(x)^(k-2) (1 - sin(x)^2) wherever sin(x) also occurs, until no
/// such factor is left; like terms then cancel, which is where sin^2 + cos^2 = 1 takes effect.
Polynomial apply_pythagoras(Graph& graph, Polynomial p) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (const auto& [m, c] : p) {
      for (std::size_t k = 0; k < m.size(); ++k) {
        const Node factor = graph.node(m[k].first);  // a copy: make() below may grow the node array
        if (factor.op != Op::Cos || m[k].second < 2) continue;
        const ExprId sine = graph.make(Op::Sin, factor.a);
        bool sine_present = false;
        for (const auto& [other, unused] : p)
          for (const auto& [a, e] : other) sine_present = sine_present || a == sine;
        if (!sine_present) continue;
        Monomial rest = m;
        rest[k].second -= 2;
        if (rest[k].second == 0) rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
        const double coefficient = c;
        const Monomial original = m;
        p.erase(original);
        add_term(p, rest, coefficient);                                         // c rest * 1
        add_term(p, multiply(graph, rest, Monomial{{sine, 2}}), -coefficient);  // - c rest sin^2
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
    for (const auto& [a, e] : m) term = graph.make(Op::Mul, term, graph.int_pow(a, e));
    sum = graph.make(Op::Add, sum, term);
  }
  return sum;
}

}  // namespace

std::vector<ExprId> simplify_trig(Graph& graph, std::span<const ExprId> roots, int max_terms) {
  // The forms are taken before any rewrite adds nodes, and the rewrites run root by root.
  const NormalForms form = normalize(graph, roots, static_cast<std::size_t>(max_terms));
  std::vector<ExprId> out;
  out.reserve(roots.size());
  for (const ExprId root : roots) {
    const auto& normal = form.at(root.value);
    out.push_back(normal ? rebuild(graph, apply_pythagoras(graph, *normal)) : root);
  }
  return out;
}

}  // namespace flightsim::sym
