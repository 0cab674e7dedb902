// flightsim::sym - comparisons, selections, minima and an arg-min written in arithmetic (copysign,
// products, sums), so that generated code decides without branches and still returns exact values.
#pragma once

#include "generator/sym/expr.h"

namespace flightsim::sym {

/// 1 where a < b, else 0 (also for a == b, except a = -0, b = +0, which gives 1): 0.5 - copysign(0.5, a - b).
Expr is_less(const Expr& a, const Expr& b);

/// `if_one` where `flag` is 1, `if_zero` where it is 0: (1 - flag) if_zero + flag if_one. For a flag of
/// exactly 0 or 1 and finite operands the result is one of them exactly (a product by 0 adds +-0).
Expr select(const Expr& flag, const Expr& if_one, const Expr& if_zero);

Expr min(const Expr& a, const Expr& b);
Expr max(const Expr& a, const Expr& b);
/// x limited to [lo, hi] (lo <= hi), exactly one of x, lo, hi.
Expr clamp(const Expr& x, const Expr& lo, const Expr& hi);

/// The smallest of a sequence of values and where it was, both exact: a candidate replaces the current
/// one only when it is strictly smaller (the first of equal values wins) and its weight is 1.
class ArgMin {
 public:
  ArgMin(const Expr& first_value, double first_index);
  /// Offers `value` as candidate `index`; `weight` (exactly 0 or 1) 0 leaves it out. `value` must be
  /// finite even when left out (0 * inf would be NaN).
  void offer(const Expr& value, double index, const Expr& weight);
  void offer(const Expr& value, double index);
  const Expr& value() const { return value_; }
  const Expr& index() const { return index_; }

 private:
  Expr value_, index_;
};

}  // namespace flightsim::sym
