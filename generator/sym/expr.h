// flightsim::sym - Expr, a value handle on a graph node, so model code reads like the equations.
#pragma once

#include "generator/sym/graph.h"

namespace flightsim::sym {

/// A node of a Graph, with arithmetic. Cheap to copy. Combining handles of different graphs throws
/// Error. The graph must outlive every handle on it.
class Expr {
 public:
  Expr(Graph& graph, ExprId id) : graph_(&graph), id_(id) {}

  Graph& graph() const { return *graph_; }
  ExprId id() const { return id_; }
  const Node& node() const { return graph_->node(id_); }

  /// Structural identity (hash-consing makes it structural equality of the expressions).
  bool same_as(const Expr& other) const { return graph_ == other.graph_ && id_ == other.id_; }

  Expr& operator+=(const Expr& rhs);
  Expr& operator-=(const Expr& rhs);
  Expr& operator*=(const Expr& rhs);

 private:
  Graph* graph_;
  ExprId id_;
};

Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);
Expr operator+(const Expr& a, double b);
Expr operator+(double a, const Expr& b);
Expr operator-(const Expr& a, double b);
Expr operator-(double a, const Expr& b);
Expr operator*(const Expr& a, double b);
Expr operator*(double a, const Expr& b);
Expr operator/(const Expr& a, double b);
Expr operator/(double a, const Expr& b);

Expr sqrt(const Expr& a);
Expr sin(const Expr& a);
Expr cos(const Expr& a);
Expr square(const Expr& a);
Expr pow(const Expr& a, int exponent);
/// |magnitude| with the sign of `sign` (branch-free).
Expr copysign(const Expr& magnitude, const Expr& sign);

/// Convenience factories on a graph.
Expr symbol(Graph& graph, std::string_view name);
Expr constant(Graph& graph, double value);

}  // namespace flightsim::sym
