// flightsim::codegen - which functions read a struct argument (see struct_input.h).
#include "generator/codegen/struct_input.h"

#include <set>
#include <string>

#include "generator/sym/traversal.h"

namespace flightsim::codegen {

void add_struct_input(const sym::Graph& g, std::vector<FunctionSpec>& specs, const Argument& argument) {
  std::vector<bool> is_element(g.size(), false);
  for (const sym::ExprId id : argument.elements) is_element[id.value] = true;
  std::set<std::string> readers;
  for (FunctionSpec& spec : specs) {
    std::vector<sym::ExprId> roots;
    for (const Argument& out : spec.outputs) roots.insert(roots.end(), out.elements.begin(), out.elements.end());
    for (const Call& call : spec.calls)
      for (const Argument& passed : call.arguments)
        roots.insert(roots.end(), passed.elements.begin(), passed.elements.end());
    bool reads = false;
    for (const sym::ExprId id : sym::reachable_nodes(g, roots)) reads = reads || is_element[id.value];
    for (Call& call : spec.calls) {
      if (!readers.contains(call.callee)) continue;
      call.arguments.insert(call.arguments.begin(), argument);
      reads = true;
    }
    if (!reads) continue;
    spec.inputs.insert(spec.inputs.begin(), argument);
    readers.insert(spec.name);
  }
}

}  // namespace flightsim::codegen
