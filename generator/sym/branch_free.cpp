// flightsim::sym - branch-free decisions from copysign and exact products by 0 and 1.
#include "generator/sym/branch_free.h"

namespace flightsim::sym {

Expr is_less(const Expr& a, const Expr& b) {
  Graph& g = a.graph();
  // a - b < 0 (or -0, only when a = -0 and b = +0) gives copysign -0.5; a rounded difference never
  // changes sign, so the flag is the exact comparison.
  return 0.5 - copysign(constant(g, 0.5), a - b);
}

Expr select(const Expr& flag, const Expr& if_one, const Expr& if_zero) {
  return (1.0 - flag) * if_zero + flag * if_one;
}

Expr min(const Expr& a, const Expr& b) { return select(is_less(b, a), b, a); }

Expr max(const Expr& a, const Expr& b) { return select(is_less(a, b), b, a); }

Expr clamp(const Expr& x, const Expr& lo, const Expr& hi) { return min(max(x, lo), hi); }

ArgMin::ArgMin(const Expr& first_value, double first_index)
    : value_(first_value), index_(constant(first_value.graph(), first_index)) {}

void ArgMin::offer(const Expr& value, double index, const Expr& weight) {
  const Expr take = weight * is_less(value, value_);
  value_ = select(take, value, value_);
  index_ = select(take, constant(value.graph(), index), index_);
}

void ArgMin::offer(const Expr& value, double index) {
  const Expr take = is_less(value, value_);
  value_ = select(take, value, value_);
  index_ = select(take, constant(value.graph(), index), index_);
}

}  // namespace flightsim::sym
