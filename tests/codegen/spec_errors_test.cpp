// Generator input errors: a spec whose graph divides by a constant zero fails at construction
// (sym::Error), and a spec whose outputs need anything but its declared inputs fails in the scheduler
// (codegen::Error naming the function and the output element).
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/codegen/emit.h"
#include "generator/codegen/error.h"
#include "generator/codegen/function_spec.h"
#include "generator/codegen/output.h"
#include "generator/codegen/schedule.h"
#include "generator/sym/check.h"
#include "generator/sym/matrix.h"
#include "generator/sym/substitute.h"

namespace {

namespace sym = flightsim::sym;
namespace codegen = flightsim::codegen;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

codegen::Argument input_of(const char* name, const std::vector<Expr>& symbols) {
  std::vector<ExprId> ids;
  std::vector<std::string> names;
  for (const Expr& s : symbols) {
    ids.push_back(s.id());
    names.push_back(s.node().op == sym::Op::Symbol ? s.graph().symbol_name(s.id()) : "expr");
  }
  return codegen::eigen_argument(name, static_cast<int>(ids.size()), 1, ids, "input", "-", names);
}

codegen::Argument output_of(const char* name, const std::vector<Expr>& values) {
  std::vector<ExprId> ids;
  for (const Expr& v : values) ids.push_back(v.id());
  return codegen::eigen_argument(name, static_cast<int>(ids.size()), 1, ids, "output", "-");
}

/// Schedules and emits `spec` with the real templates; "" or the codegen::Error message.
std::string emit_error(const Graph& g, const codegen::FunctionSpec& spec) {
  try {
    const codegen::Program program = codegen::build_program(g, spec);
    const codegen::FileSpec file{"names.h", "names", "name clash test", "spec_errors_test.cpp", "", {}, ""};
    codegen::emit_header(file, {spec}, {program}, codegen::load_templates(FLIGHTSIM_TEMPLATE_DIR));
  } catch (const codegen::Error& e) {
    return e.what();
  }
  return "";
}

/// Schedules `spec` (which may call `callees`) and checks it is rejected with a codegen::Error whose
/// message has every fragment.
void check_rejected(const Graph& g, const codegen::FunctionSpec& spec, const std::vector<std::string>& fragments,
                    const codegen::CalleeStats& callees = {}) {
  std::string message = "<no exception>";
  try {
    codegen::build_program(g, spec, callees);
  } catch (const codegen::Error& e) {
    message = e.what();
  }
  for (const std::string& fragment : fragments) {
    INFO("function " << spec.name << ": message [" << message << "] should contain [" << fragment << "]");
    CHECK(message.find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("A spec whose graph divides by a constant zero fails while the graph is built", "[schedule]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), h = sym::symbol(g, "h");
  CHECK_THROWS_AS(x / (h - h), sym::Error);
  CHECK_THROWS_AS(sym::pow(h - h, -1), sym::Error);
  // Baking a parameter whose value makes a divisor zero is the same error, raised by substitute.
  const ExprId per_height = (x / h).id();
  CHECK_THROWS_AS(sym::substitute(g, std::span(&per_height, 1), {{h.id(), g.constant(0.0)}}), sym::Error);
  CHECK_THROWS_WITH(sym::substitute(g, std::span(&per_height, 1), {{h.id(), g.constant(0.0)}}),
                    Catch::Contains("division by a constant zero"));
}

TEST_CASE("An output using a symbol that no argument declares is rejected naming function, element and symbol",
          "[schedule]") {
  Graph g;
  const Expr q = sym::symbol(g, "q"), undeclared = sym::symbol(g, "wind_speed");
  const codegen::FunctionSpec spec{
      "drag",
      "uses a symbol it does not declare",
      {input_of("pose", {q})},
      {output_of("F", {q * 2.0, q + 1.0}), output_of("M", {q, sym::sin(q), q * undeclared})}};
  check_rejected(g, spec, {"drag", "M[2]", "'wind_speed'"});
}

TEST_CASE("An output needing another function's input is rejected naming function and element", "[schedule]") {
  // Both functions live in one graph (as in the catalog): declaring `gain` in one does not make it
  // available to the other.
  Graph g;
  const Expr x = sym::symbol(g, "x"), gain = sym::symbol(g, "gain");
  const codegen::FunctionSpec with_gain{
      "scaled", "declares gain", {input_of("in", {x}), input_of("k", {gain})}, {output_of("y", {x * gain})}};
  CHECK_NOTHROW(codegen::build_program(g, with_gain));
  const codegen::FunctionSpec without{
      "unscaled", "forgot gain", {input_of("in", {x})}, {output_of("y", {x + 1.0, x * gain})}};
  check_rejected(g, without, {"unscaled", "y[1]", "'gain'"});
}

TEST_CASE("An input element that is an expression, not a symbol, is rejected naming function and input", "[schedule]") {
  Graph g;
  const Expr x = sym::symbol(g, "x");
  const codegen::FunctionSpec spec{
      "bad_input", "input is x + 1", {input_of("in", {x, x + 1.0})}, {output_of("y", {x * 3.0})}};
  check_rejected(g, spec, {"bad_input", "in[1]", "not a symbol"});
}

TEST_CASE("Matrices and expressions from two graphs cannot be combined into one spec", "[schedule]") {
  Graph first, second;
  const Expr a = sym::symbol(first, "a"), b = sym::symbol(second, "b");
  sym::Vector<2> v(first);
  CHECK_THROWS_AS(v.set(0, b), sym::Error);
  CHECK_THROWS_AS(sym::Vector<2>(first, {a, b}), sym::Error);
  CHECK_THROWS_AS(a - b, sym::Error);
}

TEST_CASE("Names that would clash in the emitted C++ are rejected instead of emitted", "[schedule]") {
  // Each spec below is accepted by the emitter today and yields a header that does not compile
  // (`const T angle = angle(0);`, a second `t0`, a local called `T`, an output named like a local).
  Graph g;
  const Expr theta = sym::symbol(g, "theta"), x = sym::symbol(g, "x");
  const auto with_names = [&](const char* function, const char* input_arg, std::vector<std::string> locals,
                              const char* output_arg) {
    codegen::FunctionSpec spec{function, "name clash", {}, {output_of(output_arg, {sym::sin(theta) * x})}};
    spec.inputs.push_back(
        codegen::eigen_argument(input_arg, 2, 1, {theta.id(), x.id()}, "input", "-", std::move(locals)));
    return spec;
  };
  struct Clash {
    codegen::FunctionSpec spec;
    std::string name;
  };
  const std::vector<Clash> clashes = {
      {with_names("local_is_argument", "angle", {"angle", "x"}, "y"), "angle"},
      {with_names("local_is_temp", "in", {"t0", "x"}, "y"), "t0"},
      {with_names("local_is_scalar_type", "in", {"T", "x"}, "y"), "T"},
      {with_names("output_is_local", "in", {"theta", "x"}, "x"), "x"},
      {with_names("duplicate_locals", "in", {"theta", "theta"}, "y"), "theta"},
  };
  for (const Clash& clash : clashes) {
    const std::string message = emit_error(g, clash.spec);
    INFO("function " << clash.spec.name << ": error [" << message << "] should name it and '" << clash.name << "'");
    const bool names_function = message.find(clash.spec.name) != std::string::npos;
    const bool names_clash = message.find("'" + clash.name + "'") != std::string::npos;
    CHECK(names_function);
    CHECK(names_clash);
  }
  CHECK(emit_error(g, with_names("no_clash", "in", {"theta", "x"}, "y")).empty());
}

TEST_CASE("Calls are checked: known callee, results used only after their call, fresh result symbols", "[schedule]") {
  Graph g;
  const Expr x = sym::symbol(g, "x"), r1 = sym::symbol(g, "r1"), r2 = sym::symbol(g, "r2");
  const codegen::CalleeStats callees{{"square", codegen::OpStats{0, 1, 0, 0, 0, 0}}};
  const auto caller = [&](const char* name, std::vector<codegen::Call> calls, std::vector<Expr> outputs) {
    return codegen::FunctionSpec{
        name, "calls square", {input_of("in", {x})}, {output_of("y", outputs)}, std::move(calls)};
  };
  const auto rejected = [&](const codegen::FunctionSpec& spec, const std::vector<std::string>& fragments) {
    check_rejected(g, spec, fragments, callees);
  };
  const codegen::Call square_x{"square", {input_of("in", {x})}, input_of("r", {r1})};
  const codegen::FunctionSpec fine =
      caller("fine", {square_x, {"square", {output_of("arg", {r1 + 1.0})}, input_of("s", {r2})}}, {r1 * r2});
  const codegen::Program program = codegen::build_program(g, fine, callees);
  CHECK(program.calls.size() == 2);
  CHECK(program.calls[0].arguments == std::vector<std::string>{"in"});   // an input, passed by name
  CHECK(program.calls[1].arguments == std::vector<std::string>{"arg"});  // built from the first result
  CHECK(program.stats.muls == 3);                                        // r1 * r2 and one per call
  CHECK(program.stats.adds == 1);

  rejected(caller("unknown_callee", {{"cube", {input_of("in", {x})}, input_of("r", {r1})}}, {r1}),
           {"unknown_callee", "calls cube", "not generated before it"});
  rejected(caller("result_too_early",
                  {{"square", {output_of("arg", {r2 * 2.0})}, input_of("r", {r1})},
                   {"square", {input_of("in", {x})}, input_of("s", {r2})}},
                  {r1}),
           {"result_too_early", "argument arg[0] of call 1 (square)", "'r2'", "before the call that returns it"});
  rejected(caller("result_is_input", {{"square", {input_of("in", {x})}, input_of("r", {x})}}, {x}),
           {"result_is_input", "result r[0] of call 1 (square)", "not a fresh symbol"});
  rejected(caller("result_name_clash", {{"square", {input_of("in", {x})}, input_of("in", {r1})}}, {r1}),
           {"result_name_clash", "'in'"});
}
