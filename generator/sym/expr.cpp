// flightsim::sym - Expr operators: thin wrappers over Graph::make with a same-graph check.
#include "generator/sym/expr.h"

#include "generator/sym/check.h"

namespace flightsim::sym {
namespace {

Graph& common_graph(const Expr& a, const Expr& b) {
  if (&a.graph() != &b.graph()) throw Error("expressions from different graphs cannot be combined");
  return a.graph();
}

Expr binary(Op op, const Expr& a, const Expr& b) {
  Graph& graph = common_graph(a, b);
  return {graph, graph.make(op, a.id(), b.id())};
}

Expr unary(Op op, const Expr& a) { return {a.graph(), a.graph().make(op, a.id())}; }

Expr lift(const Expr& like, double value) { return {like.graph(), like.graph().constant(value)}; }

}  // namespace

Expr& Expr::operator+=(const Expr& rhs) { return *this = *this + rhs; }
Expr& Expr::operator-=(const Expr& rhs) { return *this = *this - rhs; }
Expr& Expr::operator*=(const Expr& rhs) { return *this = *this * rhs; }

Expr operator+(const Expr& a, const Expr& b) { return binary(Op::Add, a, b); }
Expr operator-(const Expr& a, const Expr& b) { return binary(Op::Sub, a, b); }
Expr operator*(const Expr& a, const Expr& b) { return binary(Op::Mul, a, b); }
Expr operator/(const Expr& a, const Expr& b) { return binary(Op::Div, a, b); }
Expr operator-(const Expr& a) { return unary(Op::Neg, a); }
Expr operator+(const Expr& a, double b) { return a + lift(a, b); }
Expr operator+(double a, const Expr& b) { return lift(b, a) + b; }
Expr operator-(const Expr& a, double b) { return a - lift(a, b); }
Expr operator-(double a, const Expr& b) { return lift(b, a) - b; }
Expr operator*(const Expr& a, double b) { return a * lift(a, b); }
Expr operator*(double a, const Expr& b) { return lift(b, a) * b; }
Expr operator/(const Expr& a, double b) { return a / lift(a, b); }
Expr operator/(double a, const Expr& b) { return lift(b, a) / b; }

Expr sqrt(const Expr& a) { return unary(Op::Sqrt, a); }
Expr sin(const Expr& a) { return unary(Op::Sin, a); }
Expr cos(const Expr& a) { return unary(Op::Cos, a); }
Expr square(const Expr& a) { return pow(a, 2); }
Expr pow(const Expr& a, int exponent) { return {a.graph(), a.graph().int_pow(a.id(), exponent)}; }
Expr copysign(const Expr& magnitude, const Expr& sign) { return binary(Op::CopySign, magnitude, sign); }

Expr symbol(Graph& graph, std::string_view name) { return {graph, graph.symbol(name)}; }
Expr constant(Graph& graph, double value) { return {graph, graph.constant(value)}; }

}  // namespace flightsim::sym
