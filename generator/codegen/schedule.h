// flightsim::codegen - from a graph and a function spec to a linear SSA program.
//
// Invariants of a Program:
// - It contains exactly the nodes reachable from the spec's outputs (dead nodes are dropped), each
//   once: a node shared by several outputs or several parents is one temporary (this is where the
//   graph's structural CSE becomes CSE of the emitted code, across all outputs of the function).
// - Instructions are in ascending ExprId order, which is topological, except that cos(x) is moved
//   right after sin(x) (or vice versa) so the compiler can fuse them into one sincos call.
// - Temporaries are numbered t0, t1, ... by position in this function only: no global counter, so
//   output is deterministic and independent of what was generated before.
// - Leaves are never temporaries: inputs are read from unpacked locals, constants printed as literals.
#pragma once

#include <string>
#include <vector>

#include "generator/codegen/function_spec.h"
#include "generator/sym/graph.h"

namespace flightsim::codegen {

struct Operand {
  enum class Kind { Temp, Input, Literal };
  Kind kind = Kind::Literal;
  int index = 0;        ///< temp number or input slot
  double literal = 0.0;
};

struct Instruction {
  int temp = 0;
  sym::Op op = sym::Op::Add;
  Operand a;
  Operand b;
  int exponent = 0;     ///< IntPow only
};

struct InputSlot {
  std::string local_name;  ///< e.g. q1
  std::string access;      ///< e.g. pose(0)
};

struct OutputSlot {
  std::string access;      ///< e.g. result(3) or F(2)
  Operand value;
};

/// Arithmetic cost after CSE. An integer power x^n counts as the multiplications of square-and-multiply.
struct OpStats {
  int adds = 0;        ///< additions and subtractions
  int muls = 0;
  int divs = 0;
  int sqrts = 0;
  int trig = 0;        ///< sin and cos calls
  int other = 0;       ///< negations and copysign
  int total() const { return adds + muls + divs + sqrts + trig + other; }
};

struct Program {
  std::string function_name;
  std::vector<InputSlot> inputs;     ///< only the inputs the outputs depend on, in declaration order
  std::vector<std::string> unused_arguments;
  std::vector<Instruction> instructions;
  std::vector<OutputSlot> outputs;
  OpStats stats;
};

/// Schedules `spec`. Throws Error naming the function, the output element and the symbol when an
/// output depends on a symbol that is not one of the declared inputs.
Program build_program(const sym::Graph& graph, const FunctionSpec& spec);

/// Multiplications square-and-multiply needs for x^n (n >= 2).
int multiplications_for_power(int exponent);

}  // namespace flightsim::codegen
