// flightsim::codegen - reachability, sincos pairing, temp numbering and op counting.
#include "generator/codegen/schedule.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "generator/codegen/error.h"
#include "generator/sym/traversal.h"

namespace flightsim::codegen {
namespace {

using sym::ExprId;
using sym::Op;

void count(OpStats& stats, const sym::Node& node) {
  switch (sym::traits(node.op).cost) {
    case sym::Cost::AddSub: ++stats.adds; break;
    case sym::Cost::Mul: ++stats.muls; break;
    case sym::Cost::Div: ++stats.divs; break;
    case sym::Cost::Sqrt: ++stats.sqrts; break;
    case sym::Cost::Trig: ++stats.trig; break;
    case sym::Cost::Other: ++stats.other; break;
    case sym::Cost::Power: {
      const int n = static_cast<int>(node.payload);
      stats.muls += multiplications_for_power(std::abs(n));
      if (n < 0) ++stats.divs;
      break;
    }
    case sym::Cost::None: break;
  }
}

/// Values that a segment of the body computes, each labelled for error messages
/// ("output F[2]", "argument residual[0] of call 1 (solve_6x6)").
struct LabelledRoots {
  std::vector<std::string> labels;
  std::vector<ExprId> roots;
};

/// The label of the first root whose value needs `symbol`.
std::string root_needing(const sym::Graph& graph, const LabelledRoots& values, ExprId symbol) {
  for (std::size_t k = 0; k < values.roots.size(); ++k) {
    for (const ExprId id : sym::reachable_nodes(graph, std::span(&values.roots[k], 1)))
      if (id == symbol) return values.labels[k];
  }
  return "?";
}

void add_roots(LabelledRoots& values, const Argument& argument, const std::string& label_format) {
  for (std::size_t k = 0; k < argument.elements.size(); ++k) {
    values.labels.push_back(fmt::format(fmt::runtime(label_format), argument.name, k));
    values.roots.push_back(argument.elements[k]);
  }
}

/// Schedule::size's order: `reachable` (a segment's nodes in post-order), with each sin/cos pair of one
/// argument made adjacent.
std::vector<ExprId> depth_first_order(const sym::Graph& graph, const std::vector<ExprId>& reachable) {
  std::map<ExprId, ExprId> sin_of, cos_of;  // argument -> node
  for (const ExprId id : reachable) {
    const sym::Node& n = graph.node(id);
    if (n.op == Op::Sin) sin_of[n.a] = id;
    if (n.op == Op::Cos) cos_of[n.a] = id;
  }
  std::vector<ExprId> order;
  std::vector<bool> emitted(graph.size(), false);
  for (const ExprId id : reachable) {
    if (emitted[id.value]) continue;
    order.push_back(id);
    emitted[id.value] = true;
    const sym::Node& n = graph.node(id);
    const auto& partners = n.op == Op::Sin ? cos_of : sin_of;
    if (n.op != Op::Sin && n.op != Op::Cos) continue;
    if (const auto partner = partners.find(n.a); partner != partners.end() && !emitted[partner->second.value]) {
      order.push_back(partner->second);  // its only operand precedes `id`, so this stays topological
      emitted[partner->second.value] = true;
    }
  }
  return order;
}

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
/// 4 x it gains 194 -> 184, and the parameterized solver loses nothing beyond the noise.
constexpr int kLiveValues = 16;

/// Schedule::latency's order: `nodes` (a segment in post-order) list-scheduled. Of the nodes whose
/// operands are computed, the next is the one with the longest chain of latencies from it to the end
/// of the segment (ties: the earlier in post-order), so that long chains start first and the short
/// work fills the gaps. From kLiveValues live values on, the one that frees the most of them (then
/// the longest chain); from 4 kLiveValues on, the one that frees the most, then the earliest in
/// post-order (depth first). A sin or cos is followed by its partner, as in depth_first_order.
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
  const auto make_ready = [&](std::size_t k) {
    gain[k] = gain_of(k);
    by_chain.insert({-chain[k], k});
    by_gain.insert({-gain[k], -chain[k], k});
    by_depth.insert({-gain[k], k});
  };
  for (std::size_t k = 0; k < count; ++k)
    if (waiting[k] == 0) make_ready(k);
  std::vector<ExprId> order;
  std::vector<bool> ordered(count, false);
  int live = 0;
  const auto take = [&](std::size_t k) {
    by_chain.erase({-chain[k], k});
    by_gain.erase({-gain[k], -chain[k], k});
    by_depth.erase({-gain[k], k});
    order.push_back(nodes[k]);
    ordered[k] = true;
    live += is_leaf(k) || users[k].empty() ? 0 : 1;
    for (const std::size_t operand : operands[k]) {
      if (--unordered_users[operand] == 0 && !is_leaf(operand)) --live;
      if (unordered_users[operand] != 1 || is_leaf(operand)) continue;
      for (const std::size_t last : users[operand]) {  // its last user now frees it
        if (ordered[last] || waiting[last] != 0) continue;
        by_gain.erase({-gain[last], -chain[last], last});
        by_depth.erase({-gain[last], last});
        gain[last] = gain_of(last);
        by_gain.insert({-gain[last], -chain[last], last});
        by_depth.insert({-gain[last], last});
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

/// Segments of at most this many operations keep the depth-first order under Schedule::latency too: an
/// out-of-order core reorders within its window of instructions in flight (320 on AMD's Zen 4, 448 on
/// Zen 5), so a segment that fits in it gains nothing from reordering and depth first keeps fewer
/// values live (measured, native, ns per call, list-scheduled against depth first: leg_rates, 252
/// operations, 42.5 -> 45.9; leg_jacobian 53.5 -> 57.1).
constexpr std::size_t kReorderWindow = 320;

std::vector<ExprId> emission_order(const sym::Graph& graph, const std::vector<ExprId>& nodes, Schedule schedule) {
  const auto operations = static_cast<std::size_t>(std::count_if(
      nodes.begin(), nodes.end(), [&graph](ExprId id) { return sym::traits(graph.node(id).op).arity > 0; }));
  return schedule == Schedule::latency && operations > kReorderWindow ? latency_order(graph, nodes)
                                                                      : depth_first_order(graph, nodes);
}

bool is_temp_name(const std::string& name) {
  return name.size() > 1 && name[0] == 't' && name.find_first_not_of("0123456789", 1) == std::string::npos;
}

/// Every name the emitted body declares must be unique in the function: locals of the unpacked
/// inputs, temporaries t<N>, the scalar type T, and the parameter names (outputs too: a single output
/// is also the local that is returned), and the locals that calls build and return.
void check_names(const FunctionSpec& spec, const Program& program) {
  std::map<std::string, std::string> declared;  // name -> what declares it
  const auto declare = [&spec, &declared](const std::string& name, const std::string& what) {
    if (name == "T" || is_temp_name(name)) {
      throw Error(
          fmt::format("function {}: {} '{}' clashes with a name the generated code reserves", spec.name, what, name));
    }
    const auto [it, inserted] = declared.emplace(name, what);
    if (!inserted)
      throw Error(
          fmt::format("function {}: {} '{}' clashes with {} of the same name", spec.name, what, name, it->second));
  };
  for (const Argument& a : spec.inputs) declare(a.name, "input argument");
  for (const Argument& a : spec.outputs) declare(a.name, "output argument");
  for (const InputSlot& in : program.inputs) declare(in.local_name, "input local");
  for (const CallStatement& call : program.calls) {
    for (const ArgumentLocal& local : call.locals) declare(local.name, "argument local of a call to " + call.callee);
    declare(call.result_name, "result of a call to " + call.callee);
  }
  for (const CallResultSlot& slot : program.call_results) declare(slot.local_name, "call result local");
}

/// The text passing `argument` to a call when it is exactly one of the caller's inputs or an earlier
/// call's result; empty when it must be built.
std::string passed_by_name(const FunctionSpec& spec, std::size_t call, const Argument& argument) {
  for (const Argument& in : spec.inputs)
    if (in.elements == argument.elements) return in.name;
  for (std::size_t earlier = 0; earlier < call; ++earlier)
    if (spec.calls[earlier].result.elements == argument.elements) return spec.calls[earlier].result.name;
  return {};
}

/// What segment `i` of the body must compute: the built arguments of call i, or (after the last call)
/// the outputs.
LabelledRoots segment_roots(const FunctionSpec& spec, std::size_t i) {
  LabelledRoots values;
  if (i == spec.calls.size()) {
    for (const Argument& out : spec.outputs) add_roots(values, out, "output {}[{}]");
    return values;
  }
  const Call& call = spec.calls[i];
  for (const Argument& argument : call.arguments) {
    if (passed_by_name(spec, i, argument).empty())
      add_roots(values, argument, fmt::format("argument {{}}[{{}}] of call {} ({})", i + 1, call.callee));
  }
  return values;
}

ElementRef element_of(const Argument& argument, std::size_t k) {
  return {argument.name, argument.shape, argument.positions[k]};
}

using InputIndex = std::map<ExprId, std::pair<std::string, ElementRef>>;    // symbol -> (local, element)
using ResultIndex = std::map<ExprId, std::pair<std::size_t, std::size_t>>;  // symbol -> (call, element)

InputIndex index_inputs(const sym::Graph& graph, const FunctionSpec& spec) {
  InputIndex input_of;
  for (const Argument& in : spec.inputs) {
    for (std::size_t k = 0; k < in.elements.size(); ++k) {
      if (graph.node(in.elements[k]).op != Op::Symbol) {
        throw Error(fmt::format("function {}: input {}[{}] is not a symbol", spec.name, in.name, k));
      }
      input_of.emplace(in.elements[k], std::pair{in.element_names[k], element_of(in, k)});
    }
  }
  return input_of;
}

ResultIndex index_call_results(const sym::Graph& graph, const FunctionSpec& spec, const InputIndex& input_of) {
  ResultIndex result_of;
  for (std::size_t c = 0; c < spec.calls.size(); ++c) {
    const Argument& result = spec.calls[c].result;
    for (std::size_t k = 0; k < result.elements.size(); ++k) {
      const ExprId element = result.elements[k];
      if (graph.node(element).op != Op::Symbol || input_of.contains(element) || result_of.contains(element)) {
        throw Error(fmt::format("function {}: result {}[{}] of call {} ({}) is not a fresh symbol", spec.name,
                                result.name, k, c + 1, spec.calls[c].callee));
      }
      result_of.emplace(element, std::pair{c, k});
    }
  }
  return result_of;
}

/// The nodes of each segment (calls + 1 of them) and the symbols that instructions or outputs read.
struct Segments {
  std::vector<std::vector<ExprId>> nodes;
  std::vector<bool> used;
};

/// Each node belongs to the first segment that reaches it; a segment may read inputs and the results
/// of the calls before it.
Segments cut_into_segments(const sym::Graph& graph, const FunctionSpec& spec, const InputIndex& input_of,
                           const ResultIndex& result_of) {
  Segments segments{std::vector<std::vector<ExprId>>(spec.calls.size() + 1), std::vector<bool>(graph.size(), false)};
  std::vector<bool> claimed(graph.size(), false);
  for (std::size_t s = 0; s < segments.nodes.size(); ++s) {
    const LabelledRoots values = segment_roots(spec, s);
    // Last root first: on the Cortex-M4F build (tests/firmware) fewer values stay live, e.g. 30.7 KiB
    // of flash for all solvers instead of 32.6 KiB first root first (mass_matrix 3.7 instead of 4.6).
    const std::vector<ExprId> last_root_first(values.roots.rbegin(), values.roots.rend());
    for (const ExprId id : sym::reachable_nodes(graph, last_root_first)) {
      if (claimed[id.value]) continue;
      claimed[id.value] = true;
      segments.nodes[s].push_back(id);
      if (graph.node(id).op != Op::Symbol) continue;
      const auto result = result_of.find(id);
      if (!input_of.contains(id) && (result == result_of.end() || result->second.first >= s)) {
        throw Error(fmt::format("function {}: {} depends on symbol '{}', which is not an input{}", spec.name,
                                root_needing(graph, values, id), graph.symbol_name(id),
                                result == result_of.end() ? "" : " before the call that returns it"));
      }
      segments.used[id.value] = true;
    }
  }
  return segments;
}

/// The operand that reads each node once it is computed (or unpacked, or a literal).
class Operands {
 public:
  explicit Operands(std::size_t nodes) : of_(nodes), known_(nodes, false) {}
  void set(ExprId id, Operand operand) {
    of_[id.value] = operand;
    known_[id.value] = true;
  }
  bool known(ExprId id) const { return known_[id.value]; }
  const Operand& operator[](ExprId id) const { return of_[id.value]; }

 private:
  std::vector<Operand> of_;
  std::vector<bool> known_;
};

/// Input slots for the input elements the body reads, and the arguments it never reads.
void unpack_inputs(const FunctionSpec& spec, const InputIndex& input_of, const std::vector<bool>& used,
                   Operands& operands, Program& program) {
  const auto passed_to_a_call = [&spec](const Argument& in) {
    for (std::size_t c = 0; c < spec.calls.size(); ++c)
      for (const Argument& argument : spec.calls[c].arguments)
        if (passed_by_name(spec, c, argument) == in.name) return true;
    return false;
  };
  for (const Argument& in : spec.inputs) {
    bool any = passed_to_a_call(in);
    for (const ExprId element : in.elements) {
      if (!used[element.value]) continue;
      any = true;
      if (operands.known(element)) continue;  // an input listed twice
      operands.set(element, {Operand::Kind::Input, static_cast<int>(program.inputs.size()), 0.0});
      const auto& [local, at] = input_of.at(element);
      program.inputs.push_back({local, at});
    }
    if (!any) program.unused_arguments.push_back(in.name);
  }
}

/// Call-result slots for the result elements the body reads.
void unpack_call_results(const FunctionSpec& spec, const std::vector<bool>& used, Operands& operands,
                         Program& program) {
  for (std::size_t c = 0; c < spec.calls.size(); ++c) {
    const Argument& result = spec.calls[c].result;
    for (std::size_t k = 0; k < result.elements.size(); ++k) {
      if (!used[result.elements[k].value]) continue;
      operands.set(result.elements[k], {Operand::Kind::CallResult, static_cast<int>(program.call_results.size()), 0.0});
      program.call_results.push_back({result.element_names[k], element_of(result, k), c});
    }
  }
}

/// Literals for the constants of one segment, then one numbered temporary per computed node.
void compute_segment(const sym::Graph& graph, const std::vector<ExprId>& nodes, Schedule schedule, Operands& operands,
                     Program& program) {
  for (const ExprId id : nodes)
    if (graph.node(id).op == Op::Constant) operands.set(id, {Operand::Kind::Literal, 0, graph.node(id).payload});
  for (const ExprId id : emission_order(graph, nodes, schedule)) {
    const sym::Node& n = graph.node(id);
    if (n.op == Op::Constant || n.op == Op::Symbol) continue;
    Instruction instruction;
    instruction.temp = static_cast<int>(program.instructions.size());
    instruction.op = n.op;
    instruction.a = operands[n.a];
    if (sym::traits(n.op).arity == 2) instruction.b = operands[n.b];
    if (n.op == Op::IntPow) instruction.exponent = static_cast<int>(n.payload);
    operands.set(id, {Operand::Kind::Temp, instruction.temp, 0.0});
    program.instructions.push_back(instruction);
    count(program.stats, n);
  }
}

/// Call `c` after the instructions so far: arguments passed by name or built in locals.
void place_call(const FunctionSpec& spec, std::size_t c, const CalleeStats& callees, const Operands& operands,
                Program& program) {
  const Call& call = spec.calls[c];
  const auto callee = callees.find(call.callee);
  if (callee == callees.end()) {
    throw Error(fmt::format("function {}: calls {}, which is not generated before it", spec.name, call.callee));
  }
  CallStatement statement{program.instructions.size(), call.callee, {}, {}, call.result.shape, call.result.name};
  for (const Argument& argument : call.arguments) {
    std::string name = passed_by_name(spec, c, argument);
    if (name.empty()) {
      ArgumentLocal local{argument.shape, argument.name, {}};
      for (std::size_t k = 0; k < argument.elements.size(); ++k)
        local.fills.push_back({element_of(argument, k), operands[argument.elements[k]]});
      statement.locals.push_back(std::move(local));
      name = argument.name;
    }
    statement.arguments.push_back(std::move(name));
  }
  program.calls.push_back(std::move(statement));
  program.stats += callee->second;
}

}  // namespace

int multiplications_for_power(int exponent) {
  const auto n = static_cast<unsigned>(exponent);
  return (std::bit_width(n) - 1) + (std::popcount(n) - 1);  // squarings + extra multiplications
}

Program build_program(const sym::Graph& graph, const FunctionSpec& spec, const CalleeStats& callees,
                      Schedule schedule) {
  Program program;
  program.function_name = spec.name;
  const InputIndex input_of = index_inputs(graph, spec);
  const ResultIndex result_of = index_call_results(graph, spec, input_of);
  const Segments segments = cut_into_segments(graph, spec, input_of, result_of);
  Operands operands(graph.size());
  unpack_inputs(spec, input_of, segments.used, operands, program);
  unpack_call_results(spec, segments.used, operands, program);
  for (std::size_t s = 0; s < segments.nodes.size(); ++s) {
    compute_segment(graph, segments.nodes[s], schedule, operands, program);
    if (s < spec.calls.size()) place_call(spec, s, callees, operands, program);
  }
  check_names(spec, program);
  for (const Argument& out : spec.outputs)
    for (std::size_t k = 0; k < out.elements.size(); ++k)
      program.outputs.push_back({element_of(out, k), operands[out.elements[k]]});
  return program;
}

std::vector<Program> build_programs(const sym::Graph& graph, const std::vector<FunctionSpec>& specs,
                                    Schedule schedule) {
  std::vector<Program> programs;
  CalleeStats earlier;
  for (const FunctionSpec& spec : specs) {
    programs.push_back(build_program(graph, spec, earlier, schedule));
    earlier.emplace(spec.name, programs.back().stats);
  }
  return programs;
}

}  // namespace flightsim::codegen
