// GiNaC benchmark peer, code half: the simple common-subexpression pass a GiNaC user writes (GiNaC has
// none), and operation counts read off the expression trees that csrc_double prints.
//
// The pass is two walks over the outputs of ONE function. The first counts, in post-order, how often
// each non-trivial subexpression (neither symbol nor number) occurs, and does not descend into an
// occurrence it has seen before, so children of a repeated subtree count once. The second rebuilds
// every output bottom-up, replacing each subexpression seen more than once by a temporary t<N>, named
// in the order the temporaries are created, which is a valid evaluation order. Both walks are keyed
// by std::map<ex, ..., ex_is_less>, i.e. by structure, and are memoised, so shared subtrees of the
// expression DAG are visited once. What GiNaC's own canonical form hides (a partial product a*b inside
// a*b*c, sqrt(x) versus 1/sqrt(x)) stays hidden: that is the point of a "simplest" peer.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <ginac/ginac.h>

namespace flightsim::peers::ginac_gen {

/// One temporary: `const double name = value;` where value may use earlier temporaries.
struct Temporary {
  GiNaC::symbol name;
  GiNaC::ex value;
};

/// The CSE'd form of one function's outputs.
struct CseResult {
  std::vector<Temporary> temporaries;  ///< in evaluation order
  std::vector<GiNaC::ex> outputs;      ///< same order as the input outputs, over inputs and temporaries
};

/// Runs the pass over `outputs`; temporaries are named `prefix` + 0, 1, ...
CseResult eliminate_common_subexpressions(const std::vector<GiNaC::ex>& outputs, const std::string& prefix);

/// Arithmetic of the C code csrc_double prints for an expression, counted from its tree exactly as the
/// printer spells it: an n-term sum is n−1 additions, x^3 of a symbol is x*x*x, a negative integer power
/// is a division, a leading −1 coefficient a negation, anything else under pow() a call.
struct OpCounts {
  std::size_t additions = 0;
  std::size_t multiplications = 0;
  std::size_t divisions = 0;
  std::size_t negations = 0;
  std::map<std::string, std::size_t> calls;  ///< function name (sin, cos, pow) -> number of calls

  /// Sum of every field (each call counts one).
  std::size_t total() const;
  OpCounts& operator+=(const OpCounts& other);
};

/// Counts of one expression tree whose leaves are symbols (inputs or temporaries) and numbers.
OpCounts count_printed_ops(const GiNaC::ex& e);

/// Counts of a whole CSE'd function: every temporary's value and every output.
OpCounts count_printed_ops(const CseResult& result);

}  // namespace flightsim::peers::ginac_gen
