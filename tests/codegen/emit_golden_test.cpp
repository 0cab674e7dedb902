// codegen::emit_header on tiny hand-built specs, rendered with the real templates/ and compared byte
// for byte with the approved files in tests/codegen/golden/. `FLIGHTSIM_UPDATE_GOLDEN=1` (or the
// `update-golden` target) rewrites the approved files instead; review the diff before committing.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "generator/codegen/emit.h"
#include "generator/codegen/output.h"
#include "generator/sym/expr.h"

namespace {

namespace sym = flightsim::sym;
namespace codegen = flightsim::codegen;
using sym::Expr;
using sym::ExprId;
using sym::Graph;

/// True for the golden files: they are rewritten by this test, not by update-generated.
const char* const kRegenerateGolden = "To regenerate, run\n//   cmake --build build --target update-golden";

std::vector<ExprId> ids_of(const std::vector<Expr>& exprs) {
  std::vector<ExprId> ids;
  for (const Expr& e : exprs) ids.push_back(e.id());
  return ids;
}

codegen::Argument vector_input(const char* name, const std::vector<Expr>& symbols, const char* doc, const char* units) {
  std::vector<std::string> names;
  for (const Expr& s : symbols) names.push_back(s.graph().symbol_name(s.id()));
  return codegen::eigen_argument(name, static_cast<int>(symbols.size()), 1, ids_of(symbols), doc, units, names);
}

std::string emit(const Graph& g, const codegen::FileSpec& file, const std::vector<codegen::FunctionSpec>& specs) {
  return codegen::emit_header(file, specs, codegen::build_programs(g, specs),
                              codegen::load_templates(FLIGHTSIM_TEMPLATE_DIR))
      .text;
}

/// Four templated functions: a by-value vector result with a sin/cos pair, every scalar op kind
/// with literals, out-parameters with an unused input, a bare-input and a constant output, and sin and
/// cos of five input angles (sin_cos_each four at a time, then one).
/// `trig`: how sin and cos are spelled (flightsim-codegen --trig; the golden file has the default).
std::string templated_functions(codegen::Trig trig = codegen::Trig::kernel) {
  Graph g;
  const Expr theta = sym::symbol(g, "theta"), x = sym::symbol(g, "x"), y = sym::symbol(g, "y");
  const Expr c = sym::cos(theta), s = sym::sin(theta);
  const Expr u = sym::symbol(g, "u"), v = sym::symbol(g, "v"), w = sym::symbol(g, "w");
  const Expr mixed =
      sym::copysign(u, v) / (w * w + 0.1) - sym::pow(u, -3) * 2.5 + sym::sqrt(v * v + 1.0) - sym::pow(w, 5);
  const Expr a0 = sym::symbol(g, "a0"), a1 = sym::symbol(g, "a1"), ignored = sym::symbol(g, "ignored");
  std::vector<Expr> turns;
  Expr sines = sym::constant(g, 0.0), cosines = sym::constant(g, 0.0);
  for (const char* name : {"turn1", "turn2", "turn3", "turn4", "turn5"}) {
    turns.push_back(sym::symbol(g, name));
    sines = sines + sym::sin(turns.back());
    cosines = cosines + sym::cos(turns.back());
  }
  const std::vector<codegen::FunctionSpec> specs{
      {"rotate_2d",
       "Rotates v by angle (counter-clockwise).",
       {vector_input("angle", {theta}, "rotation angle", "rad"), vector_input("v", {x, y}, "vector", "m")},
       {codegen::eigen_argument("rotated", 2, 1, ids_of({c * x - s * y, s * x + c * y}), "rotated vector", "m")}},
      {"mixed_ops",
       "Every scalar op once: copysign, division, negative and positive powers, sqrt, literals.",
       {vector_input("in", {u, v, w}, "u, v, w", "-")},
       {codegen::eigen_argument("value", 1, 1, ids_of({mixed}), "the mixture", "-")}},
      {"split_outputs",
       "Several outputs are written through references.\nThe doc comment may span lines.",
       {vector_input("a", {a0, a1}, "two numbers", "-"), vector_input("unused", {ignored}, "not needed", "-")},
       {codegen::eigen_argument("sum_and_difference", 2, 1, ids_of({a0 + a1, a0 - a1}), "a0 + a1, a0 - a1", "-"),
        codegen::eigen_argument("outer", 2, 2, ids_of({a0, a0 * a1, a1 * a0, sym::constant(g, 0.1)}),
                                "a0, a0 a1; a1 a0, 0.1", "-")}},
      {"sum_of_turns",
       "Sums of the sines and of the cosines of five angles.",
       {vector_input("turns", turns, "five angles", "rad")},
       {codegen::eigen_argument("sums", 2, 1, ids_of({sines, cosines}), "sum of sines, sum of cosines", "-")}},
  };
  const codegen::FileSpec file{"templated_functions.h",
                               "flightsim::golden::templated",
                               "Golden emitter output: templated functions.",
                               "tests/codegen/emit_golden_test.cpp",
                               "",
                               {},
                               kRegenerateGolden,
                               trig};
  return emit(g, file, specs);
}

/// A fixed scalar type, a parameter struct with defaults, a function reading the struct, and a function
/// calling it twice (the struct and an input passed by name, then an argument built from the result).
std::string fixed_scalar_with_struct() {
  Graph g;
  const Expr gain = sym::symbol(g, "gain"), off0 = sym::symbol(g, "offsets_0"), off1 = sym::symbol(g, "offsets_1");
  const Expr x0 = sym::symbol(g, "x0"), x1 = sym::symbol(g, "x1");
  const Expr once0 = sym::symbol(g, "once0"), once1 = sym::symbol(g, "once1");
  const Expr twice0 = sym::symbol(g, "twice0"), twice1 = sym::symbol(g, "twice1");
  codegen::Argument params;
  params.name = "params";
  params.shape = codegen::struct_shape("Gains");
  params.doc = "gain and offsets";
  params.units = "-, m";
  params.elements = ids_of({gain, off0, off1});
  params.positions = {{0, 0, "gain", {}}, {0, 0, "offsets", 0}, {0, 0, "offsets", 1}};
  params.element_names = {"gain", "offsets_0", "offsets_1"};
  const std::vector<codegen::FunctionSpec> specs{
      {"apply_gain",
       "gain x + offsets.",
       {params, vector_input("x", {x0, x1}, "input", "m")},
       {codegen::eigen_argument("y", 2, 1, ids_of({gain * x0 + off0, gain * x1 + off1}), "output", "m")}},
      {"apply_gain_twice",
       "apply_gain of (2 y0, x1) with y = apply_gain(x), plus y.",
       {params, vector_input("x", {x0, x1}, "input", "m")},
       {codegen::eigen_argument("z", 2, 1, ids_of({twice0 + once0, twice1 + once1}), "output", "m")},
       {{"apply_gain", {params, vector_input("x", {x0, x1}, "", "")}, vector_input("once", {once0, once1}, "", "")},
        {"apply_gain",
         {params, codegen::eigen_argument("scaled", 2, 1, ids_of({once0 * 2.0, x1}), "", "")},
         vector_input("twice", {twice0, twice1}, "", "")}}},
  };
  const codegen::StructSpec gains{
      "Gains",
      "A gain and two offsets.",
      "default_gains",
      {{"gain", 1, 1, "multiplier (-)", {1.5}}, {"offsets", 2, 1, "added (m)", {0.25, -1e-7}}}};
  const codegen::FileSpec file{"fixed_scalar_with_struct.h",
                               "golden_fixed",
                               "Golden emitter output: float, with a struct.",
                               "tests/codegen/emit_golden_test.cpp",
                               "float",
                               {gains},
                               kRegenerateGolden};
  return emit(g, file, specs);
}

bool update_requested() {
  const char* flag = std::getenv("FLIGHTSIM_UPDATE_GOLDEN");
  return flag != nullptr && std::string(flag) == "1";
}

/// Line number (1-based) of the first difference, and the two lines, for the failure message.
std::string first_difference(const std::string& golden, const std::string& actual) {
  std::istringstream g(golden), a(actual);
  std::string lg, la;
  for (int line = 1;; ++line) {
    const bool has_g = static_cast<bool>(std::getline(g, lg));
    const bool has_a = static_cast<bool>(std::getline(a, la));
    if (!has_g && !has_a) return "only in line endings";
    if (!has_g || !has_a || lg != la) {
      return "line " + std::to_string(line) + "\n  golden: " + (has_g ? lg : "<end of file>") +
             "\n  actual: " + (has_a ? la : "<end of file>");
    }
  }
}

/// Compares `actual` with the golden file `name` (or rewrites it when an update is requested).
void check_golden(const std::string& name, const std::string& actual) {
  const std::string path = std::string(FLIGHTSIM_GOLDEN_DIR) + "/" + name;
  if (update_requested()) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << actual;
    WARN("rewrote " << path);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  INFO("golden file " << path << " (create or update it with FLIGHTSIM_UPDATE_GOLDEN=1 or the update-golden target)");
  REQUIRE(in);
  std::ostringstream golden;
  golden << in.rdbuf();
  INFO("first difference at " << first_difference(golden.str(), actual) << "\nfull output:\n" << actual);
  CHECK(golden.str() == actual);
}

}  // namespace

TEST_CASE("Templated functions render exactly as the approved golden file", "[golden]") {
  check_golden("templated_functions.h", templated_functions());
}

TEST_CASE("A fixed-scalar header with a parameter struct renders exactly as the approved golden file", "[golden]") {
  check_golden("fixed_scalar_with_struct.h", fixed_scalar_with_struct());
}

TEST_CASE("With --trig std, sin and cos are the standard library's and the header carries no kernel", "[golden]") {
  const std::string with_kernel = templated_functions(codegen::Trig::kernel),
                    with_std = templated_functions(codegen::Trig::library);
  CHECK(with_kernel.find("const SinCos<T> sc0 = sin_cos(theta);") != std::string::npos);
  CHECK(with_kernel.find("std::sin") == std::string::npos);
  // The standard library's, called unqualified so that a packet scalar's overloads are found too.
  CHECK(with_std.find("using std::cos;") != std::string::npos);
  CHECK(with_std.find("using std::sin;") != std::string::npos);
  CHECK(with_std.find(" = cos(theta);") != std::string::npos);
  CHECK(with_std.find(" = sin(theta);") != std::string::npos);
  CHECK(with_std.find("sin_cos") == std::string::npos);
}

TEST_CASE("Under --trig auto the header adds float and double overloads of sin_cos to the kernel", "[golden]") {
  const std::string automatic = templated_functions(codegen::Trig::automatic),
                    kernel = templated_functions(codegen::Trig::kernel);
  const std::string overload = "inline SinCos<double> sin_cos(double x) noexcept";
  CHECK(automatic.find(overload) != std::string::npos);
  CHECK(kernel.find(overload) == std::string::npos);
  for (const std::string* header : {&automatic, &kernel}) {
    CHECK(header->find("inline SinCos<T> sin_cos(const T& x) noexcept") != std::string::npos);
    CHECK(header->find("const SinCos<T> sc0 = sin_cos(theta);") != std::string::npos);
  }
}

TEST_CASE("Emitting the same specs twice gives the same bytes", "[golden]") {
  CHECK(templated_functions() == templated_functions());
  CHECK(fixed_scalar_with_struct() == fixed_scalar_with_struct());
}
