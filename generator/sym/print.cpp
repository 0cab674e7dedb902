// flightsim::sym - the debug printer. Recursion is bounded by `max_nodes`, not by the graph depth.
#include "generator/sym/print.h"

#include <fmt/format.h>

namespace flightsim::sym {
namespace {

void print_node(const Graph& graph, ExprId id, int& budget, std::string& out) {
  const Node& node = graph.node(id);
  if (node.op == Op::Constant) {
    out += fmt::format("{}", node.payload);
    return;
  }
  if (node.op == Op::Symbol) {
    out += graph.symbol_name(id);
    return;
  }
  if (--budget < 0) {
    out += fmt::format("#{}", id.value);
    return;
  }
  const OpTraits t = traits(node.op);
  if (node.op == Op::IntPow) {
    out += "(";
    print_node(graph, node.a, budget, out);
    out += fmt::format(")^{}", node.payload);
  } else if (t.infix && t.arity == 1) {
    out += "-(";
    print_node(graph, node.a, budget, out);
    out += ")";
  } else if (t.infix) {
    out += "(";
    print_node(graph, node.a, budget, out);
    out += fmt::format(" {} ", t.cpp);
    print_node(graph, node.b, budget, out);
    out += ")";
  } else {
    out += fmt::format("{}(", t.name);
    print_node(graph, node.a, budget, out);
    if (t.arity == 2) {
      out += ", ";
      print_node(graph, node.b, budget, out);
    }
    out += ")";
  }
}

}  // namespace

std::string to_string(const Graph& graph, ExprId id, int max_nodes) {
  std::string out;
  int budget = max_nodes;
  print_node(graph, id, budget, out);
  return out;
}

}  // namespace flightsim::sym
