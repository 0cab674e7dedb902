// flightsim::codegen - reachability, sincos pairing, temp numbering and op counting.
#include "generator/codegen/schedule.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <map>

#include <fmt/format.h>

#include "generator/codegen/error.h"
#include "generator/codegen/list_schedule.h"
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
  return (static_cast<int>(std::bit_width(n)) - 1) + (std::popcount(n) - 1);  // squarings + extra multiplications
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
