// flightsim::sym - the single numeric definition of every op.
#include "generator/sym/op.h"

#include <cmath>

#include "generator/sym/check.h"

namespace flightsim::sym {

double evaluate_op(Op op, double a, double b) {
  switch (op) {
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Neg: return -a;
    case Op::IntPow: return std::pow(a, b);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::CopySign: return std::copysign(a, b);
    case Op::Constant:
    case Op::Symbol: break;
  }
  FLIGHTSIM_CHECK(false, "evaluate_op called on a leaf");
  return 0.0;
}

}  // namespace flightsim::sym
