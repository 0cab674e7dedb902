// flightsim::sym - the closed set of scalar operations and their traits.
//
// Every operation the expression graph knows is listed here once. `traits(Op)` is a switch with no
// default, so adding an enumerator without its traits is a -Wswitch warning (an error under
// FLIGHTSIM_WERROR). `evaluate_op` is the one numeric definition of each op, shared by constant
// folding and the interpreter, so the two can never disagree.
#pragma once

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
  IntPow,    // a^n, n (a non-zero integer other than 1) in the payload
  Sqrt,
  Sin,
  Cos,
  CopySign,  // |a| with the sign of b: branch-free sign selection (Householder reflections)
};

/// Static facts about an op, used by the printer, the scheduler and the tests.
struct OpTraits {
  std::string_view name;  ///< lower-case name for debug output and reports
  int arity;              ///< 0 for leaves, 1 or 2 otherwise
  bool commutative;       ///< operands may be swapped (canonical order is applied)
  std::string_view cpp;   ///< C++ spelling: infix operator or function name
  bool infix;             ///< printed as `a op b` (or `op a` if unary) instead of `f(a, b)`
};

constexpr OpTraits traits(Op op) {
  switch (op) {
    case Op::Constant: return {"constant", 0, false, "", false};
    case Op::Symbol: return {"symbol", 0, false, "", false};
    case Op::Add: return {"add", 2, true, "+", true};
    case Op::Sub: return {"sub", 2, false, "-", true};
    case Op::Mul: return {"mul", 2, true, "*", true};
    case Op::Div: return {"div", 2, false, "/", true};
    case Op::Neg: return {"neg", 1, false, "-", true};
    case Op::IntPow: return {"intpow", 1, false, "", false};
    case Op::Sqrt: return {"sqrt", 1, false, "std::sqrt", false};
    case Op::Sin: return {"sin", 1, false, "std::sin", false};
    case Op::Cos: return {"cos", 1, false, "std::cos", false};
    case Op::CopySign: return {"copysign", 2, false, "std::copysign", false};
  }
  return {"?", 0, false, "", false};  // unreachable: every enumerator is handled above
}

/// The numeric meaning of `op` on double operands (`b` is ignored by unary ops; for IntPow it is the
/// exponent). Leaves have no numeric meaning here and must not be passed.
double evaluate_op(Op op, double a, double b);

}  // namespace flightsim::sym
