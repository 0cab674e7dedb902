// codegen::build_program: topological SSA order, each reachable non-leaf once, dead code dropped,
// sin/cos pairs adjacent, deterministic temp numbering (under both schedules), what each schedule puts
// first, op counts after CSE, and the error for an output that needs a symbol which is not an input.
#include "generator/codegen/schedule.h"

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/codegen/cpp_printer.h"
#include "generator/codegen/error.h"
#include "generator/codegen/function_spec.h"
#include "generator/sym/expr.h"
#include "generator/sym/traversal.h"

namespace {

namespace sym = flightsim::sym;
namespace codegen = flightsim::codegen;
using codegen::Instruction;
using codegen::Operand;
using codegen::Program;
using sym::Expr;
using sym::ExprId;
using sym::Graph;
using sym::Op;

std::vector<ExprId> ids_of(const std::vector<Expr>& exprs) {
  std::vector<ExprId> ids;
  for (const Expr& e : exprs) ids.push_back(e.id());
  return ids;
}

/// A function `name(in) -> out` with the given input symbols and output expressions.
codegen::FunctionSpec spec_of(const std::string& name, const std::vector<Expr>& inputs,
                              const std::vector<Expr>& outputs) {
  std::vector<std::string> names;
  for (const Expr& e : inputs) names.push_back(e.graph().symbol_name(e.id()));
  return {name,
          "schedule test",
          {codegen::eigen_argument("in", static_cast<int>(inputs.size()), 1, ids_of(inputs), "inputs", "-", names)},
          {codegen::eigen_argument("out", static_cast<int>(outputs.size()), 1, ids_of(outputs), "outputs", "-")}};
}

std::string listing(const Program& p) {
  std::string text;
  for (const Instruction& ins : p.instructions)
    text += "\n  t" + std::to_string(ins.temp) + " = " + codegen::expression_text(p, ins);
  for (const codegen::OutputSlot& out : p.outputs)
    text += "\n  " + codegen::element_text(out.element) + " = " + codegen::operand_text(p, out.value);
  return text;
}

/// Reports the scheduled listing with the property that failed.
void check_program(const std::string& what, const Program& p, bool condition) {
  INFO(what << "\nprogram " << p.function_name << ":" << listing(p));
  CHECK(condition);
}

std::size_t reachable_non_leaves(const Graph& g, const std::vector<Expr>& outputs) {
  std::size_t count = 0;
  for (const ExprId id : sym::reachable_nodes(g, ids_of(outputs)))
    if (sym::traits(g.node(id).op).arity > 0) ++count;
  return count;
}

bool temps_defined_before_use(const Program& p) {
  for (std::size_t i = 0; i < p.instructions.size(); ++i) {
    const Instruction& ins = p.instructions[i];
    if (ins.temp != static_cast<int>(i)) return false;
    for (const Operand& o : {ins.a, ins.b})
      if (o.kind == Operand::Kind::Temp && o.index >= ins.temp) return false;
  }
  for (const codegen::OutputSlot& out : p.outputs)
    if (out.value.kind == Operand::Kind::Temp && out.value.index >= static_cast<int>(p.instructions.size()))
      return false;
  return true;
}

auto key_of(const Operand& o) { return std::tuple(static_cast<int>(o.kind), o.index, o.literal); }
auto key_of(const Instruction& ins) {
  return std::tuple(static_cast<int>(ins.op), key_of(ins.a),
                    sym::traits(ins.op).arity == 2 ? key_of(ins.b) : key_of(Operand{}), ins.exponent);
}

bool no_duplicate_instructions(const Program& p) {
  std::set<decltype(key_of(Instruction{}))> seen;
  for (const Instruction& ins : p.instructions)
    if (!seen.insert(key_of(ins)).second) return false;
  return true;
}

bool same_program(const Program& a, const Program& b) {
  if (a.instructions.size() != b.instructions.size() || a.outputs.size() != b.outputs.size()) return false;
  for (std::size_t i = 0; i < a.instructions.size(); ++i)
    if (key_of(a.instructions[i]) != key_of(b.instructions[i])) return false;
  for (std::size_t i = 0; i < a.outputs.size(); ++i)
    if (codegen::element_text(a.outputs[i].element) != codegen::element_text(b.outputs[i].element) ||
        key_of(a.outputs[i].value) != key_of(b.outputs[i].value))
      return false;
  return listing(a) == listing(b);
}

/// A mid-sized function with sharing: a rotation-like mix of sin/cos of two angles.
struct Example {
  Graph g;
  Expr a = sym::symbol(g, "a");
  Expr b = sym::symbol(g, "b");
  Expr c = sym::symbol(g, "c");
  std::vector<Expr> outputs() {
    const Expr s = sym::sin(a), shared = (a + b) * c;
    Expr filler = b;
    for (int k = 0; k < 10; ++k) filler = filler * c + static_cast<double>(k);  // pushes cos(a) far from sin(a)
    const Expr co = sym::cos(a);
    return {s * shared + co, co * filler - shared / (b * b + 1.0), sym::sqrt(shared * shared + 1.0),
            sym::cos(b) * s - sym::sin(b)};
  }
};

}  // namespace

TEST_CASE("Instructions are in topological order and each reachable non-leaf appears exactly once", "[schedule]") {
  const codegen::Schedule schedule = GENERATE(codegen::Schedule::latency, codegen::Schedule::size);
  INFO("schedule " << (schedule == codegen::Schedule::latency ? "latency" : "size"));
  Example e;
  const std::vector<Expr> outputs = e.outputs();
  const Program p = codegen::build_program(e.g, spec_of("example", {e.a, e.b, e.c}, outputs), {}, schedule);
  check_program("temps are numbered by position and defined before use", p, temps_defined_before_use(p));
  check_program("no node is scheduled twice", p, no_duplicate_instructions(p));
  INFO("reachable non-leaves " << reachable_non_leaves(e.g, outputs) << ", instructions " << p.instructions.size());
  check_program("one instruction per reachable non-leaf", p,
                p.instructions.size() == reachable_non_leaves(e.g, outputs));
  CHECK(p.outputs.size() == outputs.size());
  CHECK(p.inputs.size() == 3);
}

TEST_CASE("Nodes the outputs do not need are dropped, and so are unused inputs", "[schedule]") {
  const codegen::Schedule schedule = GENERATE(codegen::Schedule::latency, codegen::Schedule::size);
  INFO("schedule " << (schedule == codegen::Schedule::latency ? "latency" : "size"));
  Example e;
  const std::vector<Expr> outputs = e.outputs();
  const Program clean = codegen::build_program(e.g, spec_of("clean", {e.a, e.b, e.c}, outputs), {}, schedule);
  const std::size_t size_before = e.g.size();
  const Expr unused = sym::symbol(e.g, "unused");
  const Expr dead = sym::sin(e.a * unused) + sym::cos(e.b) * 1000.0 + sym::pow(e.c, -7);  // never output
  CHECK(dead.id().value >= size_before);  // new nodes exist in the graph
  codegen::FunctionSpec spec = spec_of("with_dead_code", {e.a, e.b, e.c}, outputs);
  spec.inputs.push_back(codegen::eigen_argument("extra", 1, 1, {unused.id()}, "unused input", "-", {"unused"}));
  const Program p = codegen::build_program(e.g, spec, {}, schedule);
  check_program("dead nodes add no instruction", p, p.instructions.size() == clean.instructions.size());
  CHECK(p.inputs.size() == 3);
  REQUIRE(p.unused_arguments.size() == 1);
  CHECK(p.unused_arguments[0] == "extra");
}

TEST_CASE("sin and cos of one argument are scheduled next to each other", "[schedule]") {
  const codegen::Schedule schedule = GENERATE(codegen::Schedule::latency, codegen::Schedule::size);
  INFO("schedule " << (schedule == codegen::Schedule::latency ? "latency" : "size"));
  Example e;
  const Program p = codegen::build_program(e.g, spec_of("example", {e.a, e.b, e.c}, e.outputs()), {}, schedule);
  int pairs = 0;
  for (std::size_t i = 0; i < p.instructions.size(); ++i) {
    const Instruction& ins = p.instructions[i];
    if (ins.op != Op::Sin) continue;
    for (std::size_t j = 0; j < p.instructions.size(); ++j) {
      const Instruction& other = p.instructions[j];
      if (other.op != Op::Cos || key_of(other.a) != key_of(ins.a)) continue;
      ++pairs;
      check_program("sin at t" + std::to_string(i) + " and its cos at t" + std::to_string(j), p,
                    (i > j ? i - j : j - i) == 1);
    }
  }
  CHECK(pairs == 2);  // sin(a) with cos(a), sin(b) with cos(b)
}

TEST_CASE("Temp numbering is deterministic: two builds give the same program", "[schedule]") {
  const codegen::Schedule schedule = GENERATE(codegen::Schedule::latency, codegen::Schedule::size);
  INFO("schedule " << (schedule == codegen::Schedule::latency ? "latency" : "size"));
  Example first, second;
  const Program p1 =
      codegen::build_program(first.g, spec_of("example", {first.a, first.b, first.c}, first.outputs()), {}, schedule);
  const Program again =
      codegen::build_program(first.g, spec_of("example", {first.a, first.b, first.c}, first.outputs()), {}, schedule);
  // The second graph first builds unrelated nodes: temps are per function, not global.
  Expr noise = second.c;
  for (int k = 0; k < 50; ++k) noise = sym::sin(noise) + second.b;
  const Program unrelated =
      codegen::build_program(second.g, spec_of("noise", {second.b, second.c}, {noise}), {}, schedule);
  CHECK(unrelated.instructions.size() > 50);
  Example third;
  const Program p3 =
      codegen::build_program(third.g, spec_of("example", {third.a, third.b, third.c}, third.outputs()), {}, schedule);
  check_program("same graph, built twice", again, same_program(p1, again));
  check_program("fresh graph", p3, same_program(p1, p3));
  REQUIRE_FALSE(p1.instructions.empty());
  CHECK(p1.instructions.front().temp == 0);
}

TEST_CASE("Schedule::latency starts the longest chain first where a function exceeds a reorder window", "[schedule]") {
  Graph g;
  const Expr a = sym::symbol(g, "a"), b = sym::symbol(g, "b");
  // The chain sqrt(a) / b (sqrt 20 + division 13 cycles) and 400 short sums a k + b (6 cycles each):
  // 802 operations, more than an out-of-order core's window.
  std::vector<Expr> outputs{sym::sqrt(a) / b};
  for (int k = 2; k < 402; ++k) outputs.push_back(a * static_cast<double>(k) + b);
  const Program size = codegen::build_program(g, spec_of("size", {a, b}, outputs), {}, codegen::Schedule::size);
  const Program latency =
      codegen::build_program(g, spec_of("latency", {a, b}, outputs), {}, codegen::Schedule::latency);
  REQUIRE(latency.instructions.size() == 802);
  check_program("longest chain first", latency,
                latency.instructions[0].op == Op::Sqrt && latency.instructions[1].op == Op::Div);
  check_program("depth first from the last output", size,
                size.instructions[0].op == Op::Mul && size.instructions[800].op == Op::Sqrt);
}

TEST_CASE("Under Schedule::latency a function within the reorder window keeps the depth-first order", "[schedule]") {
  Example e;
  const Program size =
      codegen::build_program(e.g, spec_of("f", {e.a, e.b, e.c}, e.outputs()), {}, codegen::Schedule::size);
  const Program latency =
      codegen::build_program(e.g, spec_of("f", {e.a, e.b, e.c}, e.outputs()), {}, codegen::Schedule::latency);
  check_program("the same program", latency, same_program(size, latency));
}

TEST_CASE("Op counts of (a+b)*(a+b) + sin(a+b) are 4 after CSE against 6 as a tree", "[schedule]") {
  Graph g;
  const Expr a = sym::symbol(g, "a"), b = sym::symbol(g, "b");
  const Expr f = (a + b) * (a + b) + sym::sin(a + b);
  const Program p = codegen::build_program(g, spec_of("cse", {a, b}, {f}));
  // As a tree: three additions a+b, one product, one sine, one final addition.
  constexpr int kTreeOps = 6;
  INFO("stats: adds " << p.stats.adds << ", muls " << p.stats.muls << ", trig " << p.stats.trig << ", total "
                      << p.stats.total());
  check_program("a+b once, its square, its sine, the sum", p, p.instructions.size() == 4);
  CHECK(p.stats.adds == 2);
  CHECK(p.stats.muls == 1);  // the square is one multiplication
  CHECK(p.stats.trig == 1);
  CHECK(p.stats.divs == 0);
  CHECK(p.stats.total() == 4);
  CHECK(p.stats.total() < kTreeOps);
}

TEST_CASE("Integer powers are counted as square-and-multiply, negative ones with one division", "[schedule]") {
  CHECK(codegen::multiplications_for_power(2) == 1);
  CHECK(codegen::multiplications_for_power(3) == 2);
  CHECK(codegen::multiplications_for_power(4) == 2);
  CHECK(codegen::multiplications_for_power(5) == 3);
  CHECK(codegen::multiplications_for_power(8) == 3);
  CHECK(codegen::multiplications_for_power(15) == 6);
  CHECK(codegen::multiplications_for_power(16) == 4);
  Graph g;
  const Expr x = sym::symbol(g, "x");
  const Program p = codegen::build_program(g, spec_of("powers", {x}, {sym::pow(x, 5), sym::pow(x, -3)}));
  CHECK(p.stats.muls == 3 + 2);
  CHECK(p.stats.divs == 1);
}

TEST_CASE("Outputs that are inputs or constants are read directly, without temps", "[schedule]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  const Program p = codegen::build_program(g, spec_of("direct", {x, y}, {y, sym::constant(g, 2.5), x * y}));
  REQUIRE(p.outputs.size() == 3);
  CHECK(p.outputs[0].value.kind == Operand::Kind::Input);
  CHECK(p.inputs[static_cast<std::size_t>(p.outputs[0].value.index)].local_name == "y");
  CHECK(p.outputs[1].value.kind == Operand::Kind::Literal);
  CHECK(p.outputs[1].value.literal == 2.5);
  CHECK(p.outputs[2].value.kind == Operand::Kind::Temp);
  CHECK(p.instructions.size() == 1);
}

TEST_CASE("An output that needs a symbol that is not an input is rejected naming function, element and symbol",
          "[schedule]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), gain = sym::symbol(g, "gain");
  const codegen::FunctionSpec spec = spec_of("scaled", {x}, {x * 2.0, sym::sin(x) * gain});
  CHECK_THROWS_AS(codegen::build_program(g, spec), codegen::Error);
  CHECK_THROWS_WITH(codegen::build_program(g, spec),
                    Catch::Contains("scaled") && Catch::Contains("out[1]") && Catch::Contains("'gain'"));
}
