// GiNaC benchmark peer, code half: the simple CSE pass and the printed-op counter (see ginac_cse.h).
#include "benchmarks/peers/ginac/ginac_cse.h"

#include <utility>

namespace flightsim::peers::ginac_gen {
namespace {

using GiNaC::ex;
using GiNaC::is_a;
using UseCounts = std::map<ex, std::size_t, GiNaC::ex_is_less>;

bool is_trivial(const ex& e) { return is_a<GiNaC::symbol>(e) || is_a<GiNaC::numeric>(e); }

/// First walk: occurrences of every non-trivial subexpression; a repeat is counted, not re-entered.
UseCounts count_uses(const std::vector<ex>& outputs) {
  UseCounts counts;
  std::vector<ex> stack(outputs.rbegin(), outputs.rend());
  while (!stack.empty()) {
    const ex e = stack.back();
    stack.pop_back();
    if (is_trivial(e) || ++counts[e] > 1) continue;
    for (std::size_t i = 0; i < e.nops(); ++i) stack.push_back(e.op(i));
  }
  return counts;
}

/// Second walk: bottom-up rebuild through GiNaC's map(), which recurses only as deep as the
/// expression nests (tens of levels); the memo makes each distinct subexpression cost one visit.
class Rebuild : public GiNaC::map_function {
 public:
  Rebuild(UseCounts counts, std::string prefix) : counts_(std::move(counts)), prefix_(std::move(prefix)) {}

  ex operator()(const ex& e) override {
    if (is_trivial(e)) return e;
    if (const auto done = done_.find(e); done != done_.end()) return done->second;
    const ex rebuilt = e.map(*this);
    ex result = rebuilt;
    if (const auto use = counts_.find(e); use != counts_.end() && use->second > 1) {
      const GiNaC::symbol name(prefix_ + std::to_string(temporaries_.size()));
      temporaries_.push_back({name, rebuilt});
      result = name;
    }
    done_.emplace(e, result);
    return result;
  }

  std::vector<Temporary> take_temporaries() { return std::move(temporaries_); }

 private:
  UseCounts counts_;
  std::string prefix_;
  std::map<ex, ex, GiNaC::ex_is_less> done_;
  std::vector<Temporary> temporaries_;
};

bool is_negative_integer(const ex& e) { return is_a<GiNaC::numeric>(e) && e.info(GiNaC::info_flags::negint); }

/// A term's numeric coefficient (1 if none) and the rest, as add::do_print_csrc splits it.
std::pair<GiNaC::numeric, ex> split_coefficient(const ex& term) {
  if (is_a<GiNaC::mul>(term) && is_a<GiNaC::numeric>(term.op(term.nops() - 1))) {
    const GiNaC::numeric c = GiNaC::ex_to<GiNaC::numeric>(term.op(term.nops() - 1));
    return {c, term / c};
  }
  return {GiNaC::numeric(1), term};
}

/// Sum: n−1 separators, a leading "−" is a negation, a coefficient is a '*' or, for ±1/n, a '/'.
void count_add(const ex& e, OpCounts& counts, std::vector<ex>& stack) {
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const ex term = e.op(i);
    if (i > 0) ++counts.additions;
    if (is_a<GiNaC::numeric>(term)) continue;
    const auto [c, rest] = split_coefficient(term);
    if (i == 0 && c.numer() == -1) ++counts.negations;
    if (c.denom() != 1 && (c.numer() == 1 || c.numer() == -1)) {
      ++counts.divisions;
    } else if (c != 1 && c != -1) {
      ++counts.multiplications;
    }
    stack.push_back(rest);
  }
}

/// Product: a coefficient is a '*' (−1: a negation), factors are joined by '*' or, before a negative
/// integer power, '/'; such a power then prints as the positive power of its base.
void count_mul(const ex& e, OpCounts& counts, std::vector<ex>& stack) {
  std::size_t factor_index = 0;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const ex factor = e.op(i);
    if (is_a<GiNaC::numeric>(factor)) {
      ++(factor.is_equal(-1) ? counts.negations : counts.multiplications);
      continue;
    }
    const bool divides = is_a<GiNaC::power>(factor) && is_negative_integer(factor.op(1));
    if (divides) {
      ++counts.divisions;
    } else if (factor_index > 0) {
      ++counts.multiplications;
    }
    ++factor_index;
    stack.push_back(divides ? GiNaC::pow(factor.op(0), -factor.op(1)) : factor);
  }
}

/// Power: x^n of a symbol is n−1 products (and a division if n < 0), e^−1 a division, else pow().
void count_power(const ex& e, OpCounts& counts, std::vector<ex>& stack) {
  const ex base = e.op(0);
  const ex exponent = e.op(1);
  if (exponent.info(GiNaC::info_flags::integer) && is_a<GiNaC::symbol>(base)) {
    const long n = GiNaC::ex_to<GiNaC::numeric>(exponent).to_long();
    counts.multiplications += static_cast<std::size_t>(n < 0 ? -n : n) - 1;
    if (n < 0) ++counts.divisions;
    return;
  }
  if (exponent.is_equal(-1)) {
    ++counts.divisions;
  } else {
    ++counts.calls["pow"];
  }
  stack.push_back(base);
}

}  // namespace

CseResult eliminate_common_subexpressions(const std::vector<ex>& outputs, const std::string& prefix) {
  Rebuild rebuild(count_uses(outputs), prefix);
  CseResult result;
  for (const ex& output : outputs) result.outputs.push_back(rebuild(output));
  result.temporaries = rebuild.take_temporaries();
  return result;
}

std::size_t OpCounts::total() const {
  std::size_t sum = additions + multiplications + divisions + negations;
  for (const auto& [name, n] : calls) sum += n;
  return sum;
}

OpCounts& OpCounts::operator+=(const OpCounts& other) {
  additions += other.additions;
  multiplications += other.multiplications;
  divisions += other.divisions;
  negations += other.negations;
  for (const auto& [name, n] : other.calls) calls[name] += n;
  return *this;
}

OpCounts count_printed_ops(const ex& e) {
  OpCounts counts;
  std::vector<ex> stack{e};
  while (!stack.empty()) {
    const ex node = stack.back();
    stack.pop_back();
    if (is_a<GiNaC::add>(node)) {
      count_add(node, counts, stack);
    } else if (is_a<GiNaC::mul>(node)) {
      count_mul(node, counts, stack);
    } else if (is_a<GiNaC::power>(node)) {
      count_power(node, counts, stack);
    } else if (is_a<GiNaC::function>(node)) {
      ++counts.calls[GiNaC::ex_to<GiNaC::function>(node).get_name()];
      for (std::size_t i = 0; i < node.nops(); ++i) stack.push_back(node.op(i));
    }
  }
  return counts;
}

OpCounts count_printed_ops(const CseResult& result) {
  OpCounts counts;
  for (const Temporary& t : result.temporaries) counts += count_printed_ops(t.value);
  for (const ex& output : result.outputs) counts += count_printed_ops(output);
  return counts;
}

}  // namespace flightsim::peers::ginac_gen
