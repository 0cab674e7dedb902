// flightsim::codegen - C++ text of literals, operands and instructions.
#include "generator/codegen/cpp_printer.h"

#include <array>
#include <charconv>
#include <cstdlib>
#include <iterator>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "generator/sym/check.h"

namespace flightsim::codegen {
namespace {

/// x^n for n >= 1 as a product by square-and-multiply; repeated subterms are identical text,
/// which the compiler's own CSE shares without any reassociation.
std::string power_product(const std::string& base, int n) {
  if (n == 1) return base;
  const std::string half = power_product(base, n / 2);
  const std::string squared = (n / 2 == 1) ? half + " * " + half : "(" + half + ") * (" + half + ")";
  return n % 2 == 0 ? squared : "(" + squared + ") * " + base;
}

}  // namespace

std::string type_text(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::Scalar: return "T";
    case Shape::Kind::Matrix:
      return shape.cols == 1 ? fmt::format("Vec<T, {}>", shape.rows)
                             : fmt::format("Eigen::Matrix<T, {}, {}>", shape.rows, shape.cols);
    case Shape::Kind::Struct: return shape.struct_name + "<T>";
  }
  FLIGHTSIM_CHECK(false, "type_text: unknown shape kind");
  return {};
}

std::string element_text(const ElementRef& element) {
  const Position& at = element.position;
  switch (element.shape.kind) {
    case Shape::Kind::Scalar: return element.argument;
    case Shape::Kind::Matrix:
      // A vector is indexed by its row alone.
      return element.shape.cols == 1 ? fmt::format("{}({})", element.argument, at.row)
                                     : fmt::format("{}({}, {})", element.argument, at.row, at.col);
    case Shape::Kind::Struct:
      return at.index ? fmt::format("{}.{}({})", element.argument, at.field, *at.index)
                      : fmt::format("{}.{}", element.argument, at.field);
  }
  FLIGHTSIM_CHECK(false, "element_text: unknown shape kind");
  return {};
}

std::string literal_text(double value) { return fmt::format(FMT_COMPILE("T({})"), value); }

void append_operand(std::string& out, const Program& program, const Operand& operand) {
  switch (operand.kind) {
    case Operand::Kind::Temp: {
      char digits[16];
      const auto end = std::to_chars(digits, digits + sizeof digits, operand.index).ptr;
      out += 't';
      out.append(digits, end);
      return;
    }
    case Operand::Kind::Input: out += program.inputs[static_cast<std::size_t>(operand.index)].local_name; return;
    case Operand::Kind::CallResult:
      out += program.call_results[static_cast<std::size_t>(operand.index)].local_name;
      return;
    case Operand::Kind::Literal: fmt::format_to(std::back_inserter(out), FMT_COMPILE("T({})"), operand.literal); return;
  }
}

std::string operand_text(const Program& program, const Operand& operand) {
  std::string out;
  append_operand(out, program, operand);
  return out;
}

void append_expression(std::string& out, const Program& program, const Instruction& instruction) {
  const sym::OpTraits t = sym::traits(instruction.op);
  if (instruction.op == sym::Op::IntPow) {
    const std::string product = power_product(operand_text(program, instruction.a), std::abs(instruction.exponent));
    out += instruction.exponent > 0 ? product : "T(1) / (" + product + ")";
    return;
  }
  if (t.infix && t.arity == 1) {
    out += t.cpp;
    append_operand(out, program, instruction.a);
    return;
  }
  if (t.infix) {
    append_operand(out, program, instruction.a);
    out += ' ';
    out += t.cpp;
    out += ' ';
    append_operand(out, program, instruction.b);
    return;
  }
  FLIGHTSIM_CHECK(!t.cpp.empty(), "expression_text: op without a C++ spelling");
  out += t.cpp;
  out += '(';
  append_operand(out, program, instruction.a);
  if (t.arity == 2) {
    out += ", ";
    append_operand(out, program, instruction.b);
  }
  out += ')';
}

std::string math_using_declarations(const Program& program, bool through_sin_cos) {
  std::array<bool, sym::detail::kOpCount> called{};
  for (const Instruction& instruction : program.instructions) {
    const sym::OpTraits& t = sym::traits(instruction.op);
    const bool trig = instruction.op == sym::Op::Sin || instruction.op == sym::Op::Cos;
    if (!t.infix && !t.cpp.empty() && !(trig && through_sin_cos))
      called[static_cast<std::size_t>(instruction.op)] = true;
  }
  std::string out;
  for (std::size_t i = 0; i < called.size(); ++i)
    if (called[i])
      fmt::format_to(std::back_inserter(out), FMT_COMPILE("using std::{};\n"),
                     sym::traits(static_cast<sym::Op>(i)).cpp);
  return out;
}

std::string expression_text(const Program& program, const Instruction& instruction) {
  std::string out;
  append_expression(out, program, instruction);
  return out;
}

}  // namespace flightsim::codegen
