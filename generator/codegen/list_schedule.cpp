// flightsim::codegen - the list scheduler of Schedule::latency.
#include "generator/codegen/list_schedule.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "generator/codegen/schedule.h"

namespace flightsim::codegen {
namespace {

using sym::ExprId;
using sym::Op;

/// Cycles until a node's value is ready on a typical out-of-order core (the figures of the
/// critical-path counts in benchmarks/RESULTS.md), for Schedule::latency's priorities.
int latency(const sym::Node& node) {
  switch (sym::traits(node.op).cost) {
    case sym::Cost::AddSub:
    case sym::Cost::Mul:
    case sym::Cost::Other: return 3;
    case sym::Cost::Div: return 13;
    case sym::Cost::Sqrt: return 20;
    case sym::Cost::Trig: return 60;
    case sym::Cost::Power: {
      const int n = static_cast<int>(node.payload);
      return 3 * multiplications_for_power(std::abs(n)) + (n < 0 ? 13 : 0);
    }
    case sym::Cost::None: return 0;
  }
  return 0;
}

/// Live values from which Schedule::latency prefers the ready node that frees the most (an x86-64
/// core has 16 vector registers without AVX-512), and 4 x that, from which it also stops starting new
/// chains and goes depth first. Measured on the committed solvers (native, ns per call, against the
/// depth-first order): with no second limit the parameterized solver's mass_matrix went 307 -> 1375
/// and its forward_dynamics 682 -> 877 (spills; at 8 x: 691 -> 1104); at 2 x inverse_dynamics kept
/// only 196 -> 191 of the 196 -> 172 it gains at 8 x (its 6x6 solve wants its 42 values at once); at
/// 4 x it gains 194 -> 184.
constexpr int kLiveValues = 16;

}  // namespace

std::vector<ExprId> latency_order(const sym::Graph& graph, const std::vector<ExprId>& nodes) {
  const std::size_t count = nodes.size();
  std::vector<std::size_t> position(graph.size(), count);  // count: not in this segment
  for (std::size_t k = 0; k < count; ++k) position[nodes[k].value] = k;
  const auto is_leaf = [&](std::size_t k) { return sym::traits(graph.node(nodes[k]).op).arity == 0; };
  std::vector<std::vector<std::size_t>> users(count), operands(count);  // within the segment, distinct
  std::vector<int> waiting(count, 0);                                   // operands not yet ordered
  std::map<ExprId, std::size_t> sin_of, cos_of;                         // argument -> position
  for (std::size_t k = 0; k < count; ++k) {
    const sym::Node& n = graph.node(nodes[k]);
    const ExprId ids[2] = {n.a, n.b};
    for (int i = 0; i < sym::traits(n.op).arity; ++i) {
      const std::size_t operand = position[ids[i].value];
      if (operand == count || (i == 1 && ids[1] == ids[0])) continue;
      users[operand].push_back(k);
      operands[k].push_back(operand);
      ++waiting[k];
    }
    if (n.op == Op::Sin) sin_of[n.a] = k;
    if (n.op == Op::Cos) cos_of[n.a] = k;
  }
  std::vector<int> chain(count, 0);  // users come after their operands in post-order
  for (std::size_t k = count; k-- > 0;) {
    int longest = 0;
    for (const std::size_t user : users[k]) longest = std::max(longest, chain[user]);
    chain[k] = latency(graph.node(nodes[k])) + longest;
  }
  // Live values: computed non-leaves with users not yet ordered (inputs are re-read, constants are
  // literals). gain[k]: how many fewer are live once ready node k is ordered.
  std::vector<int> unordered_users(count);
  for (std::size_t k = 0; k < count; ++k) unordered_users[k] = static_cast<int>(users[k].size());
  std::vector<int> gain(count, 0);
  const auto gain_of = [&](std::size_t k) {
    int freed = 0;
    for (const std::size_t operand : operands[k]) freed += !is_leaf(operand) && unordered_users[operand] == 1;
    return freed - (is_leaf(k) ? 0 : 1);
  };
  std::set<std::pair<int, std::size_t>> by_chain;       // (-chain, position)
  std::set<std::tuple<int, int, std::size_t>> by_gain;  // (-gain, -chain, position)
  std::set<std::pair<int, std::size_t>> by_depth;       // (-gain, position): frees the most, then depth first
  const auto file_by_gain = [&](std::size_t k) {
    by_gain.insert({-gain[k], -chain[k], k});
    by_depth.insert({-gain[k], k});
  };
  const auto unfile_by_gain = [&](std::size_t k) {
    by_gain.erase({-gain[k], -chain[k], k});
    by_depth.erase({-gain[k], k});
  };
  const auto make_ready = [&](std::size_t k) {
    gain[k] = gain_of(k);
    by_chain.insert({-chain[k], k});
    file_by_gain(k);
  };
  for (std::size_t k = 0; k < count; ++k)
    if (waiting[k] == 0) make_ready(k);
  std::vector<ExprId> order;
  std::vector<bool> ordered(count, false);
  int live = 0;
  const auto take = [&](std::size_t k) {
    by_chain.erase({-chain[k], k});
    unfile_by_gain(k);
    order.push_back(nodes[k]);
    ordered[k] = true;
    live += is_leaf(k) || users[k].empty() ? 0 : 1;
    for (const std::size_t operand : operands[k]) {
      if (--unordered_users[operand] == 0 && !is_leaf(operand)) --live;
      if (unordered_users[operand] != 1 || is_leaf(operand)) continue;
      for (const std::size_t last : users[operand]) {  // its last user now frees it
        if (ordered[last] || waiting[last] != 0) continue;
        unfile_by_gain(last);
        gain[last] = gain_of(last);
        file_by_gain(last);
      }
    }
    for (const std::size_t user : users[k])
      if (--waiting[user] == 0) make_ready(user);
  };
  while (!by_chain.empty()) {
    const std::size_t k = live < kLiveValues       ? by_chain.begin()->second
                          : live < 4 * kLiveValues ? std::get<2>(*by_gain.begin())
                                                   : by_depth.begin()->second;
    take(k);
    const sym::Node& n = graph.node(nodes[k]);
    if (n.op != Op::Sin && n.op != Op::Cos) continue;
    const auto& partners = n.op == Op::Sin ? cos_of : sin_of;
    if (const auto partner = partners.find(n.a); partner != partners.end() && !ordered[partner->second])
      take(partner->second);  // ready: its only operand is that of `n`
  }
  return order;
}

}  // namespace flightsim::codegen
