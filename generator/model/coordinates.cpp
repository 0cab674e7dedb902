// flightsim::model - coordinate symbols.
#include "generator/model/coordinates.h"

#include <fmt/format.h>

namespace flightsim::model {

Coordinates make_coordinates(sym::Graph& graph, int ring_count) {
  Coordinates c;
  for (int i = 0; i < 6 + ring_count; ++i) {
    c.q.push_back(sym::symbol(graph, fmt::format("q{}", i + 1)));
    c.qd.push_back(sym::symbol(graph, fmt::format("qd{}", i + 1)));
    c.qdd.push_back(sym::symbol(graph, fmt::format("qdd{}", i + 1)));
    c.rates.emplace(c.q.back().id(), c.qd.back().id());
    c.rates.emplace(c.qd.back().id(), c.qdd.back().id());
  }
  return c;
}

}  // namespace flightsim::model
