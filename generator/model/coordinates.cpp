// flightsim::model - coordinate symbols.
#include "generator/model/coordinates.h"

#include <fmt/format.h>

namespace flightsim::model {

Coordinates make_coordinates(sym::Graph& graph) {
  Coordinates c{sym::Vector<9>(graph), sym::Vector<9>(graph), sym::Vector<9>(graph), {}};
  for (int i = 0; i < 9; ++i) {
    c.q.set(i, sym::symbol(graph, fmt::format("q{}", i + 1)));
    c.qd.set(i, sym::symbol(graph, fmt::format("qd{}", i + 1)));
    c.qdd.set(i, sym::symbol(graph, fmt::format("qdd{}", i + 1)));
    c.rates.emplace(c.q[i].id(), c.qd[i].id());
    c.rates.emplace(c.qd[i].id(), c.qdd[i].id());
  }
  return c;
}

sym::Vector<6> platform_part(const sym::Vector<9>& v) {
  sym::Vector<6> out(v.graph());
  for (int i = 0; i < 6; ++i) out.set(i, v[i]);
  return out;
}

}  // namespace flightsim::model
