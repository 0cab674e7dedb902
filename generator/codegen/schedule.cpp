// flightsim::codegen - reachability, sincos pairing, temp numbering and op counting.
#include "generator/codegen/schedule.h"

#include <bit>
#include <cstdlib>
#include <map>

#include <fmt/format.h>

#include "generator/codegen/error.h"
#include "generator/sym/traversal.h"

namespace flightsim::codegen {
namespace {

using sym::ExprId;
using sym::Op;

void count(OpStats& stats, const sym::Node& node) {
  switch (node.op) {
    case Op::Add:
    case Op::Sub: ++stats.adds; break;
    case Op::Mul: ++stats.muls; break;
    case Op::Div: ++stats.divs; break;
    case Op::IntPow: {
      const int n = static_cast<int>(node.payload);
      stats.muls += multiplications_for_power(std::abs(n));
      if (n < 0) ++stats.divs;
      break;
    }
    case Op::Sqrt: ++stats.sqrts; break;
    case Op::Sin:
    case Op::Cos: ++stats.trig; break;
    case Op::Neg:
    case Op::CopySign: ++stats.other; break;
    case Op::Constant:
    case Op::Symbol: break;
  }
}

/// The output element (function.argument[k]) whose value needs `symbol`, for error messages.
std::string output_needing(const sym::Graph& graph, const FunctionSpec& spec, ExprId symbol) {
  for (const Argument& out : spec.outputs) {
    for (std::size_t k = 0; k < out.elements.size(); ++k) {
      const ExprId root = out.elements[k];
      for (const ExprId id : sym::reachable_nodes(graph, std::span(&root, 1)))
        if (id == symbol) return fmt::format("{}[{}]", out.name, k);
    }
  }
  return "?";
}

/// Order of emission: ascending ids, with each sin/cos pair of one argument made adjacent.
std::vector<ExprId> emission_order(const sym::Graph& graph, const std::vector<ExprId>& reachable) {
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

bool is_temp_name(const std::string& name) {
  return name.size() > 1 && name[0] == 't' && name.find_first_not_of("0123456789", 1) == std::string::npos;
}

/// Every name the emitted body declares must be unique in the function: locals of the unpacked
/// inputs, temporaries t<N>, the scalar type T, and the parameter names (outputs too: a single output
/// is also the local that is returned).
void check_names(const FunctionSpec& spec, const Program& program) {
  std::map<std::string, std::string> declared;  // name -> what declares it
  const auto declare = [&spec, &declared](const std::string& name, const std::string& what) {
    if (name == "T" || is_temp_name(name)) {
      throw Error(fmt::format("function {}: {} '{}' clashes with a name the generated code reserves", spec.name, what, name));
    }
    const auto [it, inserted] = declared.emplace(name, what);
    if (!inserted) throw Error(fmt::format("function {}: {} '{}' clashes with {} of the same name", spec.name, what, name, it->second));
  };
  for (const Argument& a : spec.inputs) declare(a.name, "input argument");
  for (const Argument& a : spec.outputs) declare(a.name, "output argument");
  for (const InputSlot& in : program.inputs) declare(in.local_name, "input local");
}

}  // namespace

int multiplications_for_power(int exponent) {
  const auto n = static_cast<unsigned>(exponent);
  return (std::bit_width(n) - 1) + (std::popcount(n) - 1);  // squarings + extra multiplications
}

Program build_program(const sym::Graph& graph, const FunctionSpec& spec) {
  Program program;
  program.function_name = spec.name;
  std::map<ExprId, std::pair<std::string, std::string>> input_of;  // symbol -> (local, access)
  for (const Argument& in : spec.inputs) {
    for (std::size_t k = 0; k < in.elements.size(); ++k) {
      if (graph.node(in.elements[k]).op != Op::Symbol) {
        throw Error(fmt::format("function {}: input {}[{}] is not a symbol", spec.name, in.name, k));
      }
      input_of.emplace(in.elements[k], std::pair{in.element_names[k], in.element_access[k]});
    }
  }
  std::vector<ExprId> roots;
  for (const Argument& out : spec.outputs) roots.insert(roots.end(), out.elements.begin(), out.elements.end());
  const std::vector<ExprId> reachable = sym::reachable_nodes(graph, roots);

  std::vector<Operand> operand_of(graph.size());
  std::vector<bool> has_operand(graph.size(), false);
  std::vector<bool> used_input(graph.size(), false);
  const auto set_operand = [&](ExprId id, Operand operand) {
    operand_of[id.value] = operand;
    has_operand[id.value] = true;
  };
  for (const ExprId id : reachable) {
    const sym::Node& n = graph.node(id);
    if (n.op == Op::Constant) set_operand(id, {Operand::Kind::Literal, 0, n.payload});
    if (n.op != Op::Symbol) continue;
    if (!input_of.contains(id)) {
      throw Error(fmt::format("function {}: output {} depends on symbol '{}', which is not an input", spec.name,
                              output_needing(graph, spec, id), graph.symbol_name(id)));
    }
    used_input[id.value] = true;
  }
  for (const Argument& in : spec.inputs) {
    bool any = false;
    for (const ExprId element : in.elements) {
      if (!used_input[element.value]) continue;
      any = true;
      if (has_operand[element.value]) continue;  // an input listed twice
      set_operand(element, {Operand::Kind::Input, static_cast<int>(program.inputs.size()), 0.0});
      program.inputs.push_back({input_of[element].first, input_of[element].second});
    }
    if (!any) program.unused_arguments.push_back(in.name);
  }
  check_names(spec, program);
  for (const ExprId id : emission_order(graph, reachable)) {
    const sym::Node& n = graph.node(id);
    if (n.op == Op::Constant || n.op == Op::Symbol) continue;
    Instruction instruction;
    instruction.temp = static_cast<int>(program.instructions.size());
    instruction.op = n.op;
    instruction.a = operand_of[n.a.value];
    if (sym::traits(n.op).arity == 2) instruction.b = operand_of[n.b.value];
    if (n.op == Op::IntPow) instruction.exponent = static_cast<int>(n.payload);
    set_operand(id, {Operand::Kind::Temp, instruction.temp, 0.0});
    program.instructions.push_back(instruction);
    count(program.stats, n);
  }
  for (const Argument& out : spec.outputs)
    for (std::size_t k = 0; k < out.elements.size(); ++k)
      program.outputs.push_back({out.element_access[k], operand_of[out.elements[k].value]});
  return program;
}

}  // namespace flightsim::codegen
