// flightsim::sym - the expression graph: an append-only arena of hash-consed scalar nodes.
//
// Invariants (everything else in the generator relies on them):
// - `make` is the only door. Every node is built through it, so construction-time rewrites
//   (constant folding, x+0, x*1, x*0, x-x, -(-x), sign pulling, canonical operand order) apply to
//   every node and no later pass ever sees `x*1`.
// - Hash-consing: a node with the same op, operands and payload as an existing one is never created
//   again; the existing id is returned. So `a == b` on ids is structural equality, and common
//   subexpressions are shared by construction (a graph is the CSE'd form of its expression trees).
// - Ids are topological: children are interned before their parents, so ascending id order is a
//   valid evaluation order. But ids record construction order, which model code does not fix (C++
//   leaves the evaluation order of `a*b - c*d`'s operands unspecified: GCC and clang differ), so no
//   decision that reaches the output may depend on ids: commutative operands are put in structural
//   order (`structural_compare`), and passes walk the DAG from their roots in operand order.
// - Nodes are immutable and never removed. A generator run builds one graph per output file and
//   exits, so there is nothing to collect.
// - No global state: two graphs never interfere, and passes keep their scratch data in vectors
//   indexed by ExprId that they own.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "generator/sym/op.h"

namespace flightsim::sym {

/// Index of a node in its Graph. Regular and hashable; ids from different graphs must not be mixed.
struct ExprId {
  std::uint32_t value = 0;
  auto operator<=>(const ExprId&) const = default;
};

/// One interned node. `payload` is the value of a Constant, the index of a Symbol, or the exponent
/// of an IntPow; it is 0 otherwise.
struct Node {
  Op op = Op::Constant;
  ExprId a;
  ExprId b;
  double payload = 0.0;
  bool operator==(const Node& other) const;
};

struct NodeHash {
  std::size_t operator()(const Node& node) const;
};

class Graph {
 public:
  Graph() = default;
  Graph(const Graph&) = delete;  // Expr handles point at their graph: a copy would silently split them
  Graph& operator=(const Graph&) = delete;
  /// Moving keeps every ExprId valid but not the Expr and Matrix handles, which point at the graph:
  /// move a graph once only ids refer to it, e.g. with the FunctionSpecs built over it.
  Graph(Graph&&) noexcept = default;
  Graph& operator=(Graph&&) noexcept = default;

  /// The symbol called `name`, created on first use. Names are unique within a graph.
  ExprId symbol(std::string_view name);
  /// The constant `value` (must be finite; -0 is stored as +0).
  ExprId constant(double value);
  /// The node `op(a, b)` after construction-time rewrites; `b` is ignored by unary ops.
  /// Throws Error for a division by a constant zero or a non-finite folded constant.
  ExprId make(Op op, ExprId a, ExprId b = {});
  /// a^exponent for an integer exponent (0 gives 1, 1 gives a).
  ExprId int_pow(ExprId a, int exponent);

  const Node& node(ExprId id) const { return nodes_[id.value]; }
  std::size_t size() const { return nodes_.size(); }
  bool is_constant(ExprId id) const { return node(id).op == Op::Constant; }
  /// Value of a constant node (precondition: is_constant(id)).
  double constant_value(ExprId id) const;
  bool is_constant_value(ExprId id, double value) const;
  /// Name of a symbol node (precondition: node(id).op == Op::Symbol).
  const std::string& symbol_name(ExprId id) const;
  /// The symbol of that name, if one exists (no creation).
  bool find_symbol(std::string_view name, ExprId& out) const;

  /// Hash of the expression's structure: op, payload (a symbol's name, not its index) and the
  /// operands' structural hashes. Unlike the id it does not depend on construction order.
  std::uint64_t structural_hash(ExprId id) const { return structural_hashes_[id.value]; }
  /// A total order of expressions by structure alone: by structural hash, ties (collisions) broken
  /// by a full comparison, so equal only for the same node and independent of ids.
  std::strong_ordering structural_compare(ExprId a, ExprId b) const;

 private:
  ExprId intern(const Node& node);
  ExprId rewrite_add(ExprId a, ExprId b);
  ExprId rewrite_sub(ExprId a, ExprId b);
  ExprId rewrite_mul(ExprId a, ExprId b);
  ExprId rewrite_div(ExprId a, ExprId b);
  ExprId rewrite_neg(ExprId a);
  ExprId rewrite_unary_function(Op op, ExprId a);
  /// Structural hash of a node about to be interned (its operands already have theirs).
  std::uint64_t hash_of_new(const Node& node) const;
  /// Order of op and payload only (a symbol by its name), the first key of structural_compare's tie-break.
  std::strong_ordering compare_own_fields(ExprId a, ExprId b) const;
  /// Canonical operand order of commutative ops: a constant first, otherwise structural order.
  void canonical_order(ExprId& a, ExprId& b) const;
  /// c when a = c x and b = c y for one constant c.
  std::optional<ExprId> common_constant_factor(ExprId a, ExprId b) const;

  std::vector<Node> nodes_;
  std::vector<std::uint64_t> structural_hashes_;  // parallel to nodes_
  std::unordered_map<Node, ExprId, NodeHash> intern_;
  std::vector<std::string> symbol_names_;
  std::vector<ExprId> symbol_ids_;
  std::unordered_map<std::string, ExprId> symbols_by_name_;
};

}  // namespace flightsim::sym

template <>
struct std::hash<flightsim::sym::ExprId> {
  std::size_t operator()(flightsim::sym::ExprId id) const noexcept { return id.value; }
};
