// flightsim::codegen - what one generated function computes: named, shaped inputs and outputs whose
// elements are nodes of one graph.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "generator/sym/graph.h"

namespace flightsim::codegen {

/// What kind of value an argument is; the printer alone decides how each kind is spelled.
struct Shape {
  enum class Kind { Scalar, Matrix, Struct };
  Kind kind = Kind::Scalar;
  int rows = 1, cols = 1;   ///< Matrix only; cols == 1 is a column vector
  std::string struct_name;  ///< Struct only, e.g. Params (a template on the scalar type)
};

/// The shape of an argument of struct type `name`.
Shape struct_shape(std::string name);

/// Where one element sits inside its argument: (row, col) of a matrix, or a field of a struct and,
/// for a vector or matrix field, the index into its values. A scalar uses neither.
struct Position {
  int row = 0, col = 0;
  std::string field;
  std::optional<int> index;  ///< absent for a scalar field
};

/// One parameter of a generated function. Each element is a graph node (a symbol for inputs, any
/// expression for outputs) at a position inside the argument's shape.
struct Argument {
  std::string name;  ///< C++ parameter name
  Shape shape;
  std::string doc;    ///< one line for the doc comment
  std::string units;  ///< SI units, e.g. "m, rad"
  std::vector<sym::ExprId> elements;
  std::vector<Position> positions;         ///< one per element
  std::vector<std::string> element_names;  ///< inputs only: local variable names (q1, n1, ...)
};

/// A call of another function generated earlier into the same file, instead of inlining its body:
/// one copy of code that several functions need (the 6x6 solve, a Newton step) keeps firmware small.
/// The caller reads the callee's single output through `result`, whose elements are fresh symbols;
/// `arguments` (one per callee input, in the callee's order) hold expressions of the caller. An
/// argument whose elements are exactly an input of the caller or an earlier call's result is passed
/// by name; any other is built into a local named after the argument.
struct Call {
  std::string callee;
  std::vector<Argument> arguments;
  Argument result;  ///< name = the local holding the returned value
};

struct FunctionSpec {
  std::string name;  ///< snake_case C++ name
  std::string doc;   ///< paragraph for the doc comment (may be multi-line)
  std::vector<Argument> inputs;
  std::vector<Argument> outputs;  ///< one output is returned by value, several are out-params
  std::vector<Call> calls = {};   ///< in execution order; later calls may read earlier results
};

/// Input or output argument for a column vector (rows x 1) or a matrix. Element k of a matrix is
/// row k / cols, column k % cols (row-major `elements`).
Argument eigen_argument(std::string name, int rows, int cols, std::vector<sym::ExprId> elements, std::string doc,
                        std::string units, std::vector<std::string> element_names = {});

/// A single scalar value.
Argument scalar_argument(std::string name, sym::ExprId element, std::string doc, std::string units);

}  // namespace flightsim::codegen
