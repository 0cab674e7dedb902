// flightsim::codegen - from a graph and a function spec to a linear SSA program.
//
// Invariants of a Program:
// - It contains exactly the nodes reachable from the spec's outputs (dead nodes are dropped), each
//   once: a node shared by several outputs or several parents is one temporary (this is where the
//   graph's structural CSE becomes CSE of the emitted code, across all outputs of the function).
// - Instructions (of each segment, see calls below) are in a topological order chosen by Schedule:
//   Schedule::size keeps the depth-first post-order from the roots (the last root first, operand a
//   before operand b); Schedule::latency list-schedules the same nodes, the one with the longest
//   chain of latencies still ahead of it first. In both, cos(x) comes right after sin(x) (or vice
//   versa) so the compiler can fuse them into one sincos call. The order follows the DAG's structure
//   only, never ExprIds, which depend on the (compiler-dependent) order model code built nodes in.
// - Temporaries are numbered t0, t1, ... by position in this function only: no global counter, so
//   output is deterministic and independent of what was generated before.
// - Leaves are never temporaries: inputs are read from unpacked locals, constants printed as literals.
// - With calls (FunctionSpec::calls), the body is cut into segments: segment i computes what call i
//   needs that no earlier segment computed, then the call runs; the last segment computes the outputs.
//   A node is computed once, in the first segment that needs it.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "generator/codegen/function_spec.h"
#include "generator/sym/graph.h"

namespace flightsim::codegen {

/// The order of a function's statements (flightsim-codegen --schedule). The compiler keeps much of it:
/// an out-of-order core sees only a window of the instruction stream, and an in-order one runs it as
/// written.
enum class Schedule {
  latency,  ///< longest remaining chain first, so long chains (solves, square roots) start early: PCs
  size,     ///< depth-first from the outputs, so fewer values are live at once
};

struct Operand {
  enum class Kind { Temp, Input, Literal, CallResult };
  Kind kind = Kind::Literal;
  int index = 0;  ///< temp number, input slot or call-result slot
  double literal = 0.0;
};

struct Instruction {
  int temp = 0;
  sym::Op op = sym::Op::Add;
  Operand a;
  Operand b;
  int exponent = 0;  ///< IntPow only
};

/// One element of a named argument of the function or of a call, which the printer spells
/// (`pose(0)`, `jacobian(2, 3)`, `params.h`).
struct ElementRef {
  std::string argument;
  Shape shape;
  Position position;
};

struct InputSlot {
  std::string local_name;  ///< e.g. q1
  ElementRef element;      ///< e.g. pose(0)
};

/// An element of a call's result that the caller reads, unpacked right after the call.
struct CallResultSlot {
  std::string local_name;  ///< e.g. x1
  ElementRef element;      ///< e.g. step(0)
  std::size_t call = 0;    ///< index in Program::calls
};

/// One element of a call argument that is built in a local before the call: `element = value;`.
struct ArgumentFill {
  ElementRef element;  ///< e.g. jacobian(2, 3)
  Operand value;
};

/// A call argument built in a local (it is not already an input or an earlier result).
struct ArgumentLocal {
  Shape shape;
  std::string name;
  std::vector<ArgumentFill> fills;
};

/// A call of another generated function, emitted just before instructions[position].
struct CallStatement {
  std::size_t position = 0;
  std::string callee;
  std::vector<ArgumentLocal> locals;   ///< built first
  std::vector<std::string> arguments;  ///< names of the arguments passed, in the callee's order
  Shape result_shape;
  std::string result_name;
};

struct OutputSlot {
  ElementRef element;  ///< e.g. result(3) or F(2)
  Operand value;
};

/// Arithmetic cost after CSE. An integer power x^n counts as the multiplications of square-and-multiply.
struct OpStats {
  int adds = 0;  ///< additions and subtractions
  int muls = 0;
  int divs = 0;
  int sqrts = 0;
  int trig = 0;   ///< sin and cos calls
  int other = 0;  ///< negations and copysign
  int total() const { return adds + muls + divs + sqrts + trig + other; }
  OpStats& operator+=(const OpStats& o) {
    adds += o.adds, muls += o.muls, divs += o.divs, sqrts += o.sqrts, trig += o.trig, other += o.other;
    return *this;
  }
};

struct Program {
  std::string function_name;
  std::vector<InputSlot> inputs;  ///< only the inputs the outputs depend on, in declaration order
  std::vector<std::string> unused_arguments;
  std::vector<Instruction> instructions;
  std::vector<CallStatement> calls;  ///< ascending position
  std::vector<CallResultSlot> call_results;
  std::vector<OutputSlot> outputs;
  OpStats stats;  ///< including every callee's count, once per call
};

/// Operation counts of the functions a program may call, by name.
using CalleeStats = std::map<std::string, OpStats>;

/// Schedules `spec`. Throws Error naming the function, the output element (or call argument) and
/// the symbol when a value depends on a symbol that is neither a declared input nor the result of an
/// earlier call, and when a callee is not in `callees` (it must be generated before its callers).
Program build_program(const sym::Graph& graph, const FunctionSpec& spec, const CalleeStats& callees = {},
                      Schedule schedule = Schedule::latency);

/// Schedules the functions of one file in order, each able to call those before it.
std::vector<Program> build_programs(const sym::Graph& graph, const std::vector<FunctionSpec>& specs,
                                    Schedule schedule = Schedule::latency);

/// Multiplications square-and-multiply needs for x^n (n >= 2).
int multiplications_for_power(int exponent);

}  // namespace flightsim::codegen
