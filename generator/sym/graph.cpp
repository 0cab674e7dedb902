// flightsim::sym - hash-consing and the construction-time rewrites of Graph::make.
//
// Each rewrite is locally valid for real numbers and never increases the node count. Rewrites that
// assume finite operands (x*0 = 0, x-x = 0, x/x = 1) are the usual symbolic convention: the model
// never produces a subexpression that is infinite at a valid state.
#include "generator/sym/graph.h"

#include <bit>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "generator/sym/check.h"

namespace flightsim::sym {
namespace {

std::string describe_constant(double value) { return std::to_string(value); }

/// splitmix64's finalizer: every input bit affects every output bit.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// Order-sensitive combination, so Sub(x, y) and Sub(y, x) hash differently.
constexpr std::uint64_t combine(std::uint64_t seed, std::uint64_t value) {
  return mix64(seed ^ (value + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2)));
}

/// FNV-1a: spelled out because std::hash<std::string> may differ between standard libraries.
std::uint64_t hash_name(const std::string& name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return mix64(h);
}

}  // namespace

bool Node::operator==(const Node& other) const {
  return op == other.op && a == other.a && b == other.b &&
         std::bit_cast<std::uint64_t>(payload) == std::bit_cast<std::uint64_t>(other.payload);
}

std::size_t NodeHash::operator()(const Node& node) const {
  std::uint64_t h = static_cast<std::uint64_t>(node.op);
  const auto mix = [&h](std::uint64_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  mix(node.a.value);
  mix(node.b.value);
  mix(std::bit_cast<std::uint64_t>(node.payload));
  return static_cast<std::size_t>(h);
}

ExprId Graph::intern(const Node& node) {
  if (const auto found = intern_.find(node); found != intern_.end()) return found->second;
  const ExprId id{static_cast<std::uint32_t>(nodes_.size())};
  structural_hashes_.push_back(hash_of_new(node));
  nodes_.push_back(node);
  intern_.emplace(node, id);
  return id;
}

ExprId Graph::symbol(std::string_view name) {
  const std::string key(name);
  if (const auto found = symbols_by_name_.find(key); found != symbols_by_name_.end()) return found->second;
  FLIGHTSIM_CHECK(!name.empty(), "symbol names must not be empty");
  const double index = static_cast<double>(symbol_names_.size());
  symbol_names_.push_back(key);  // before intern: the structural hash reads the name
  const ExprId id = intern(Node{Op::Symbol, {}, {}, index});
  symbol_ids_.push_back(id);
  symbols_by_name_.emplace(key, id);
  return id;
}

bool Graph::find_symbol(std::string_view name, ExprId& out) const {
  const auto found = symbols_by_name_.find(std::string(name));
  if (found == symbols_by_name_.end()) return false;
  out = found->second;
  return true;
}

ExprId Graph::constant(double value) {
  if (!std::isfinite(value)) throw Error("constant is not finite: " + describe_constant(value));
  return intern(Node{Op::Constant, {}, {}, value == 0.0 ? 0.0 : value});  // -0 and +0 are one node
}

double Graph::constant_value(ExprId id) const {
  FLIGHTSIM_CHECK(is_constant(id), "constant_value of a non-constant node");
  return node(id).payload;
}

bool Graph::is_constant_value(ExprId id, double value) const { return is_constant(id) && node(id).payload == value; }

const std::string& Graph::symbol_name(ExprId id) const {
  FLIGHTSIM_CHECK(node(id).op == Op::Symbol, "symbol_name of a non-symbol node");
  return symbol_names_[static_cast<std::size_t>(node(id).payload)];
}

ExprId Graph::make(Op op, ExprId a, ExprId b) {
  const OpTraits t = traits(op);
  FLIGHTSIM_CHECK(t.arity > 0 && op != Op::IntPow, "make: leaves and IntPow have their own factories");
  FLIGHTSIM_CHECK(a.value < nodes_.size() && (t.arity == 1 || b.value < nodes_.size()),
                  "make: operand id does not belong to this graph");
  if (t.arity == 1) b = {};
  const bool all_constant = is_constant(a) && (t.arity == 1 || is_constant(b));
  if (op == Op::Div && is_constant_value(b, 0.0)) throw Error("division by a constant zero");
  if (all_constant) {
    const double folded = evaluate_op(op, constant_value(a), t.arity == 2 ? constant_value(b) : 0.0);
    if (!std::isfinite(folded)) {
      throw Error(std::string("folding ") + std::string(t.name) + " of constants gives a non-finite value");
    }
    return constant(folded);
  }
  switch (op) {
    case Op::Add: return rewrite_add(a, b);
    case Op::Sub: return rewrite_sub(a, b);
    case Op::Mul: return rewrite_mul(a, b);
    case Op::Div: return rewrite_div(a, b);
    case Op::Neg: return rewrite_neg(a);
    case Op::Sqrt:
    case Op::Sin:
    case Op::Cos: return rewrite_unary_function(op, a);
    case Op::CopySign:
      if (node(a).op == Op::Neg) return make(Op::CopySign, node(a).a, b);  // copysign(-x, y) = copysign(x, y)
      return intern(Node{op, a, b, 0.0});
    case Op::Constant:
    case Op::Symbol:
    case Op::IntPow: break;
  }
  FLIGHTSIM_CHECK(false, "make: unhandled op");
  return {};
}

std::uint64_t Graph::hash_of_new(const Node& node) const {
  const bool is_symbol = node.op == Op::Symbol;
  const std::uint64_t payload = is_symbol ? hash_name(symbol_names_[static_cast<std::size_t>(node.payload)])
                                          : std::bit_cast<std::uint64_t>(node.payload);
  std::uint64_t h = combine(static_cast<std::uint64_t>(node.op), payload);
  const int arity = traits(node.op).arity;
  if (arity >= 1) h = combine(h, structural_hash(node.a));
  if (arity == 2) h = combine(h, structural_hash(node.b));
  return h;
}

std::strong_ordering Graph::compare_own_fields(ExprId a, ExprId b) const {
  const Node& na = node(a);
  const Node& nb = node(b);
  if (const auto by_op = na.op <=> nb.op; by_op != 0) return by_op;
  if (na.op == Op::Symbol) return symbol_name(a).compare(symbol_name(b)) <=> 0;
  return std::bit_cast<std::uint64_t>(na.payload) <=> std::bit_cast<std::uint64_t>(nb.payload);
}

std::strong_ordering Graph::structural_compare(ExprId a, ExprId b) const {
  if (a == b) return std::strong_ordering::equal;  // hash-consing: same structure, same node
  if (const auto by_hash = structural_hash(a) <=> structural_hash(b); by_hash != 0) return by_hash;
  // A collision (rare): lexicographic over (own fields, operand a, operand b), with an explicit
  // stack because a chain of colliding operands must not recurse as deep as the graph.
  std::vector<std::pair<ExprId, ExprId>> pending{{a, b}};
  while (!pending.empty()) {
    const auto [x, y] = pending.back();
    pending.pop_back();
    if (x == y) continue;
    if (const auto by_hash = structural_hash(x) <=> structural_hash(y); by_hash != 0) return by_hash;
    if (const auto by_fields = compare_own_fields(x, y); by_fields != 0) return by_fields;
    const int arity = traits(node(x).op).arity;
    if (arity == 2) pending.emplace_back(node(x).b, node(y).b);
    if (arity >= 1) pending.emplace_back(node(x).a, node(y).a);  // on top: compared first
  }
  FLIGHTSIM_CHECK(false, "structural_compare: distinct nodes with the same structure");
  return std::strong_ordering::equal;
}

void Graph::canonical_order(ExprId& a, ExprId& b) const {
  // Constants first (so rewrites find a product's constant factor in operand a), else by structure:
  // never by id, which records the (compiler-dependent) construction order.
  const bool swap = is_constant(a) == is_constant(b) ? structural_compare(b, a) < 0 : is_constant(b);
  if (swap) std::swap(a, b);
}

std::optional<ExprId> Graph::common_constant_factor(ExprId a, ExprId b) const {
  const Node& na = node(a);
  const Node& nb = node(b);
  if (na.op == Op::Mul && nb.op == Op::Mul && na.a == nb.a && is_constant(na.a)) return na.a;
  return std::nullopt;
}

ExprId Graph::rewrite_add(ExprId a, ExprId b) {
  if (is_constant_value(a, 0.0)) return b;                        // 0 + x = x
  if (is_constant_value(b, 0.0)) return a;                        // x + 0 = x
  if (node(b).op == Op::Neg) return make(Op::Sub, a, node(b).a);  // x + (-y) = x - y
  if (node(a).op == Op::Neg) return make(Op::Sub, b, node(a).a);  // (-x) + y = y - x
  if (is_constant(a) && constant_value(a) < 0.0)
    return make(Op::Sub, b, constant(-constant_value(a)));  // (-c) + x = x - c
  if (is_constant(b) && constant_value(b) < 0.0)
    return make(Op::Sub, a, constant(-constant_value(b)));  // x + (-c) = x - c
  if (a == b) return make(Op::Mul, constant(2.0), a);       // x + x = 2x
  if (const auto c = common_constant_factor(a, b)) {        // c x + c y = c (x + y)
    return make(Op::Mul, *c, make(Op::Add, node(a).b, node(b).b));
  }
  canonical_order(a, b);
  return intern(Node{Op::Add, a, b, 0.0});
}

ExprId Graph::rewrite_sub(ExprId a, ExprId b) {
  if (is_constant_value(b, 0.0)) return a;          // x - 0 = x
  if (is_constant(b) && constant_value(b) < 0.0) {  // x - (-c) = x + c
    return make(Op::Add, a, constant(-constant_value(b)));
  }
  if (is_constant_value(a, 0.0)) return make(Op::Neg, b);         // 0 - x = -x
  if (a == b) return constant(0.0);                               // x - x = 0
  if (node(b).op == Op::Neg) return make(Op::Add, a, node(b).a);  // x - (-y) = x + y
  if (node(a).op == Op::Neg) {                                    // (-x) - y = -(x + y)
    return make(Op::Neg, make(Op::Add, node(a).a, b));
  }
  if (const auto c = common_constant_factor(a, b)) {  // c x - c y = c (x - y)
    return make(Op::Mul, *c, make(Op::Sub, node(a).b, node(b).b));
  }
  return intern(Node{Op::Sub, a, b, 0.0});
}

ExprId Graph::rewrite_mul(ExprId a, ExprId b) {
  if (is_constant_value(a, 0.0) || is_constant_value(b, 0.0)) return constant(0.0);  // x * 0 = 0
  if (is_constant_value(a, 1.0)) return b;                                           // 1 * x = x
  if (is_constant_value(b, 1.0)) return a;                                           // x * 1 = x
  if (is_constant_value(a, -1.0)) return make(Op::Neg, b);                           // -1 * x = -x
  if (is_constant_value(b, -1.0)) return make(Op::Neg, a);                           // x * -1 = -x
  if (node(a).op == Op::Neg) return make(Op::Neg, make(Op::Mul, node(a).a, b));      // (-x) y = -(x y)
  if (node(b).op == Op::Neg) return make(Op::Neg, make(Op::Mul, a, node(b).a));      // x (-y) = -(x y)
  if (a == b) return int_pow(a, 2);                                                  // x x = x^2
  const auto base_and_exponent = [this](ExprId x) {
    return node(x).op == Op::IntPow ? std::pair{node(x).a, static_cast<int>(node(x).payload)} : std::pair{x, 1};
  };
  const auto [base_a, exp_a] = base_and_exponent(a);
  const auto [base_b, exp_b] = base_and_exponent(b);
  if (base_a == base_b) return int_pow(base_a, exp_a + exp_b);  // x^m x^n = x^(m+n)
  if (is_constant(b)) std::swap(a, b);
  if (is_constant(a) && constant_value(a) < 0.0) {                         // (-c) x = -(c x): c x and
    return make(Op::Neg, make(Op::Mul, constant(-constant_value(a)), b));  // (-c) x share one product
  }
  // Operand ids are copied out before any make(): make may grow nodes_ and invalidate node() references,
  // and nested make() calls are sequenced explicitly so that node creation order is the same everywhere.
  if (is_constant(a) && node(b).op == Op::Mul && is_constant(node(b).a)) {  // c1 (c2 x) = (c1 c2) x
    const ExprId c2 = node(b).a, x = node(b).b;
    const ExprId c = make(Op::Mul, a, c2);
    return make(Op::Mul, c, x);
  }
  if (!is_constant(a) && !is_constant(b)) {
    if (node(b).op == Op::Mul && is_constant(node(b).a)) std::swap(a, b);
    if (node(a).op == Op::Mul && is_constant(node(a).a)) {
      const ExprId c1 = node(a).a, x = node(a).b;
      const ExprId c2 = node(b).a, y = node(b).b;
      if (node(b).op == Op::Mul && is_constant(c2)) {  // (c1 x)(c2 y) = (c1 c2)(x y)
        const ExprId c = make(Op::Mul, c1, c2);
        const ExprId xy = make(Op::Mul, x, y);
        return make(Op::Mul, c, xy);
      }
      if (node(b).op == Op::Div && is_constant(c2)) {  // (c1 x)(c2 / y) = x ((c1 c2) / y)
        const ExprId c = make(Op::Mul, c1, c2);
        return make(Op::Mul, x, make(Op::Div, c, y));
      }
    }
  }
  canonical_order(a, b);
  return intern(Node{Op::Mul, a, b, 0.0});
}

ExprId Graph::rewrite_div(ExprId a, ExprId b) {
  if (is_constant_value(b, 1.0)) return a;                  // x / 1 = x
  if (is_constant_value(b, -1.0)) return make(Op::Neg, a);  // x / -1 = -x
  if (is_constant_value(a, 0.0)) return constant(0.0);      // 0 / x = 0
  if (a == b) return constant(1.0);                         // x / x = 1
  if (is_constant(b)) {                                     // x / 2^k = 2^-k x (exact)
    int exponent = 0;
    const double reciprocal = 1.0 / constant_value(b);
    if (std::abs(std::frexp(constant_value(b), &exponent)) == 0.5 && std::isfinite(reciprocal)) {
      return make(Op::Mul, constant(reciprocal), a);
    }
  }
  if (node(a).op == Op::Neg) return make(Op::Neg, make(Op::Div, node(a).a, b));  // (-x)/y = -(x/y)
  if (node(b).op == Op::Neg) return make(Op::Neg, make(Op::Div, a, node(b).a));  // x/(-y) = -(x/y)
  return intern(Node{Op::Div, a, b, 0.0});
}

ExprId Graph::rewrite_neg(ExprId a) {
  if (node(a).op == Op::Neg) return node(a).a;                            // -(-x) = x
  if (node(a).op == Op::Sub) return make(Op::Sub, node(a).b, node(a).a);  // -(x - y) = y - x
  return intern(Node{Op::Neg, a, {}, 0.0});
}

ExprId Graph::rewrite_unary_function(Op op, ExprId a) {
  if (node(a).op == Op::Neg) {
    if (op == Op::Sin) return make(Op::Neg, make(Op::Sin, node(a).a));  // sin(-x) = -sin x
    if (op == Op::Cos) return make(Op::Cos, node(a).a);                 // cos(-x) = cos x
  }
  return intern(Node{op, a, {}, 0.0});
}

ExprId Graph::int_pow(ExprId a, int exponent) {
  FLIGHTSIM_CHECK(a.value < nodes_.size(), "int_pow: operand id does not belong to this graph");
  if (exponent == 0) return constant(1.0);  // x^0 = 1
  if (exponent == 1) return a;              // x^1 = x
  if (is_constant(a)) {
    if (exponent < 0 && constant_value(a) == 0.0) throw Error("division by a constant zero (negative power of 0)");
    return constant(evaluate_op(Op::IntPow, constant_value(a), exponent));
  }
  if (node(a).op == Op::IntPow) {  // (x^m)^n = x^(mn)
    return int_pow(node(a).a, static_cast<int>(node(a).payload) * exponent);
  }
  if (node(a).op == Op::Neg) {  // (-x)^n = ±x^n
    const ExprId power = int_pow(node(a).a, exponent);
    return exponent % 2 == 0 ? power : make(Op::Neg, power);
  }
  return intern(Node{Op::IntPow, a, {}, static_cast<double>(exponent)});
}

void fail_check(const char* condition, const std::string& message, const char* file, int line) {
  throw InternalError(std::string("flightsim-codegen bug: ") + message + " (" + condition + " failed at " + file + ":" +
                      std::to_string(line) + ")");
}

}  // namespace flightsim::sym
