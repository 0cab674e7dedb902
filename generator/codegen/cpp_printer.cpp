// flightsim::codegen - C++ text of literals, operands and instructions.
#include "generator/codegen/cpp_printer.h"

#include <cstdlib>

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

std::string literal_text(double value) { return fmt::format("T({})", value); }

std::string operand_text(const Program& program, const Operand& operand) {
  switch (operand.kind) {
    case Operand::Kind::Temp: return fmt::format("t{}", operand.index);
    case Operand::Kind::Input: return program.inputs[static_cast<std::size_t>(operand.index)].local_name;
    case Operand::Kind::Literal: return literal_text(operand.literal);
  }
  return {};
}

std::string expression_text(const Program& program, const Instruction& instruction) {
  const std::string a = operand_text(program, instruction.a);
  const sym::OpTraits t = sym::traits(instruction.op);
  if (instruction.op == sym::Op::IntPow) {
    const std::string product = power_product(a, std::abs(instruction.exponent));
    return instruction.exponent > 0 ? product : "T(1) / (" + product + ")";
  }
  if (t.infix && t.arity == 1) return std::string(t.cpp) + a;
  const std::string b = t.arity == 2 ? operand_text(program, instruction.b) : std::string();
  if (t.infix) return fmt::format("{} {} {}", a, t.cpp, b);
  FLIGHTSIM_CHECK(!t.cpp.empty(), "expression_text: op without a C++ spelling");
  return t.arity == 2 ? fmt::format("{}({}, {})", t.cpp, a, b) : fmt::format("{}({})", t.cpp, a);
}

}  // namespace flightsim::codegen
