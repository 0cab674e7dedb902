// The parameter schema as one table: every number or array of numbers a parameter file holds, with
// its flat name, its key in the file, its size, units, validity rule and meaning. The JSON reader's
// value checks and messages, the generator's parameter symbols and struct, and to_generated all read
// this table by name, so a new field is one new row (plus its member in Params). Ring rows exist for
// each of the three possible rings; a file with fewer rings has no values for the others.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "params/params.h"

namespace flightsim::params {

/// What a valid value of a field is (the reader's check and message).
enum class Rule {
  Finite,       ///< any finite number
  Positive,     ///< > 0
  NonNegative,  ///< >= 0
  Inertia,      ///< six entries of a physical inertia tensor (inertia_problem)
  Axis,         ///< a direction: "x", "y", "z" or a finite non-zero 3-vector, stored normalised (per point
                ///< for a point list)
  OpenAngle,    ///< an angle in (0, π) rad
  AboveOne,     ///< > 1
};

/// How the values are written in the file.
enum class Shape {
  Number,     ///< 1 value
  Array,      ///< a flat array of `size` numbers
  PointList,  ///< an array of size / 3 arrays of 3 numbers (e.g. six hinge points)
};

struct Field {
  std::string_view name;  ///< flat name: generated Params<T> member and generator symbol, e.g. outer_mass
  std::string_view key;   ///< dotted path in the parameter file, e.g. turntable.rings[0].mass
  int size;               ///< number of values (1 for a number)
  Shape shape;
  Rule rule;
  bool optional;           ///< may be absent from its section: Params keeps its initial value
  std::string_view units;  ///< SI units as the reader's messages write them, e.g. "kg·m²"
  std::string_view doc;    ///< one line incl. units, for the generated Params<T>
  bool solver_input;       ///< carried by the generated Params<T> (false: the hexagon sides, from which
                           ///< the hinge points the solver reads are derived, and the workspace limits
                           ///< and hinge axes, which no solver function reads)
  int ring;                ///< the ring (0..2) whose value this is, or -1 for the machine
  /// Where a Params holds the values; an empty span when the field's optional section is absent.
  std::span<double> (*values)(Params& params);
};

/// Every field, in the order of INTERFACE.md's parameter file.
std::span<const Field> fields();

/// The field called `name`. Throws std::invalid_argument for an unknown name (a programming error).
const Field& field(std::string_view name);

/// The values of field `name` in `params` (empty when its optional section is absent).
std::span<const double> values(const Params& params, std::string_view name);

/// The fields a solver for `ring_count` rings reads: solver inputs of the machine and of rings
/// 0..ring_count−1, in table order.
std::vector<const Field*> solver_fields(std::size_t ring_count);

}  // namespace flightsim::params
