// flightsim::codegen - the non-template argument helpers.
#include "generator/codegen/arguments.h"

#include <fmt/format.h>

#include "generator/codegen/error.h"

namespace flightsim::codegen {

std::vector<std::string> names_of(const sym::Graph& g, const std::vector<sym::ExprId>& symbols) {
  std::vector<std::string> names;
  names.reserve(symbols.size());
  for (const sym::ExprId id : symbols) names.push_back(g.symbol_name(id));
  return names;
}

std::vector<sym::ExprId> fresh_symbols(sym::Graph& g, const std::string& name, int n) {
  std::vector<sym::ExprId> symbols;
  for (int i = 0; i < n; ++i) {
    const std::string element = fmt::format("{}{}", name, i + 1);
    sym::ExprId existing{};
    if (g.find_symbol(element, existing)) throw Error(fmt::format("symbol '{}' already exists in the graph", element));
    symbols.push_back(g.symbol(element));
  }
  return symbols;
}

}  // namespace flightsim::codegen
