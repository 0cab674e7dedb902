// flightsim::sym - the closed set of scalar operations and their traits.
//
// Every operation the expression graph knows is listed here once. `detail::describe(Op)` is a switch
// with no default, so adding an enumerator without its traits is a -Wswitch warning (an error under
// FLIGHTSIM_WERROR). `evaluate_op` is the one numeric definition of each op, shared by constant
// folding and the interpreter, so the two can never disagree.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace flightsim::sym {

enum class Op : std::uint8_t {
  Constant,  // leaf: payload is the value
  Symbol,    // leaf: payload is the symbol index
  Add,
  Sub,
  Mul,
  Div,
  Neg,
  IntPow,  // a^n, n (a non-zero integer other than 1) in the payload
  Sqrt,
  Sin,
  Cos,
  CopySign,  // |a| with the sign of b: branch-free sign selection (Householder reflections)
  // A new op goes above CopySign, which stays last (detail::kOpCount counts up to it).
};

/// Which count of the operation statistics an op adds to (IntPow: the multiplications of
/// square-and-multiply, plus a division when the exponent is negative).
enum class Cost : std::uint8_t { None, AddSub, Mul, Div, Sqrt, Trig, Other, Power };

/// Static facts about an op, used by the printer, the scheduler and the tests.
struct OpTraits {
  std::string_view name;  ///< lower-case name for debug output and reports
  int arity;              ///< 0 for leaves, 1 or 2 otherwise
  bool commutative;       ///< operands may be swapped (canonical order is applied)
  std::string_view cpp;   ///< C++ spelling: infix operator, or the unqualified name of a <cmath> function
  bool infix;             ///< printed as `a op b` (or `op a` if unary) instead of `f(a, b)`
  Cost cost;              ///< its class in the operation counts
};

namespace detail {

constexpr OpTraits describe(Op op) {
  switch (op) {
    case Op::Constant: return {"constant", 0, false, "", false, Cost::None};
    case Op::Symbol: return {"symbol", 0, false, "", false, Cost::None};
    case Op::Add: return {"add", 2, true, "+", true, Cost::AddSub};
    case Op::Sub: return {"sub", 2, false, "-", true, Cost::AddSub};
    case Op::Mul: return {"mul", 2, true, "*", true, Cost::Mul};
    case Op::Div: return {"div", 2, false, "/", true, Cost::Div};
    case Op::Neg: return {"neg", 1, false, "-", true, Cost::Other};
    case Op::IntPow: return {"intpow", 1, false, "", false, Cost::Power};
    case Op::Sqrt: return {"sqrt", 1, false, "sqrt", false, Cost::Sqrt};
    case Op::Sin: return {"sin", 1, false, "sin", false, Cost::Trig};
    case Op::Cos: return {"cos", 1, false, "cos", false, Cost::Trig};
    case Op::CopySign: return {"copysign", 2, false, "copysign", false, Cost::Other};
  }
  return {"?", 0, false, "", false, Cost::None};  // unreachable: every enumerator is handled above
}

inline constexpr std::size_t kOpCount = static_cast<std::size_t>(Op::CopySign) + 1;

/// describe() of every op, computed at compile time: traits() is one indexed load on hot paths.
inline constexpr std::array<OpTraits, kOpCount> kTraits = [] {
  std::array<OpTraits, kOpCount> table{};
  for (std::size_t i = 0; i < kOpCount; ++i) table[i] = describe(static_cast<Op>(i));
  return table;
}();

}  // namespace detail

constexpr const OpTraits& traits(Op op) { return detail::kTraits[static_cast<std::size_t>(op)]; }

/// The numeric meaning of `op` on double operands (`b` is ignored by unary ops; for IntPow it is the
/// exponent). Leaves have no numeric meaning here and must not be passed.
double evaluate_op(Op op, double a, double b);

}  // namespace flightsim::sym
