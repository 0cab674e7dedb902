// flightsim::model - the generalised coordinates q1..q9 and their rates as symbols (MODEL.md table).
#pragma once

#include "generator/sym/differentiate.h"
#include "generator/sym/matrix.h"

namespace flightsim::model {

/// q (m, rad), q̇ and q̈ as symbols q1..q9, qd1..qd9, qdd1..qdd9, and the chain-rule map
/// {q_i -> qd_i, qd_i -> qdd_i} that time_derivative uses to derive rates from positions.
struct Coordinates {
  sym::Vector<9> q;
  sym::Vector<9> qd;
  sym::Vector<9> qdd;
  sym::RateMap rates;
};

Coordinates make_coordinates(sym::Graph& graph);

/// The first six entries (platform pose q1..q6, or its rates).
sym::Vector<6> platform_part(const sym::Vector<9>& v);

}  // namespace flightsim::model
