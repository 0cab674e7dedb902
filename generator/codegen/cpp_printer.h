// flightsim::codegen - every C++ spelling decision for scheduled code lives here.
//
// Literals are `T(<shortest round-trip double>)`, formatted with fmt so the text is identical on
// every platform, and cast so that no double arithmetic leaks into float code. Integer powers are
// written as products; math functions are called unqualified after a `using std::f;` in the function
// body: the std:: overloads for float and double (float stays float), and overloads found by
// argument-dependent lookup for a SIMD packet scalar (runtime/batch/packet.h).
#pragma once

#include <string>

#include "generator/codegen/schedule.h"

namespace flightsim::codegen {

/// `T(0.5)`, `T(-2)`: a scalar literal of the generated code's scalar type.
std::string literal_text(double value);

/// The C++ type of an argument: `T`, `Vec<T, 6>`, `Eigen::Matrix<T, 6, 6>`, `Params<T>`.
std::string type_text(const Shape& shape);

/// The C++ lvalue of one element: `pose(0)`, `jacobian(2, 3)`, `params.h`, `params.base_hinges(4)`.
std::string element_text(const ElementRef& element);

/// The text of one operand (a temp `t12`, an input local `q4`, or a literal).
std::string operand_text(const Program& program, const Operand& operand);

/// The right-hand side of one instruction, e.g. `t3 * t5`, `sin(q4)`, `t2 * t2 * t2`.
std::string expression_text(const Program& program, const Instruction& instruction);

/// `using std::sqrt;` and the like, one line per <cmath> function the program calls (in op order), so
/// that its unqualified calls resolve for float, double and packet scalars alike. With `through_sin_cos`
/// sin and cos are calls of the header's own sin_cos, not of <cmath>, and get no declaration.
std::string math_using_declarations(const Program& program, bool through_sin_cos);

/// Appending forms of the above, for emitting large bodies without temporary strings.
void append_operand(std::string& out, const Program& program, const Operand& operand);
void append_expression(std::string& out, const Program& program, const Instruction& instruction);

}  // namespace flightsim::codegen
