// flightsim::codegen - assembling function bodies, doc comments and structs into a header.
#include "generator/codegen/emit.h"

#include <algorithm>
#include <iterator>
#include <utility>

#include <fmt/format.h>

#include "generator/codegen/cpp_printer.h"
#include "generator/codegen/template.h"
#include "generator/sym/check.h"

namespace flightsim::codegen {
namespace {

std::string join(const std::vector<std::string>& lines, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += separator;
    out += lines[i];
  }
  return out;
}

std::string doc_comment(const FunctionSpec& spec, const Program& program) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= spec.doc.size()) {
    const std::size_t end = spec.doc.find('\n', start);
    lines.push_back("/// " + spec.doc.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  lines.push_back("///");
  const auto describe = [&lines](const char* heading, const std::vector<Argument>& args) {
    lines.push_back(fmt::format("/// {}:", heading));
    for (const Argument& a : args) lines.push_back(fmt::format("///   {} [{}]: {}", a.name, a.units, a.doc));
  };
  describe("Inputs", spec.inputs);
  describe(spec.outputs.size() == 1 ? "Returns" : "Outputs", spec.outputs);
  lines.push_back("/// " + op_count_summary(program.stats));
  return join(lines, "\n");
}

/// A call: its built arguments, the call, then the result elements the caller reads as scalars.
void append_call(std::string& out, const Program& program, std::size_t index) {
  const CallStatement& call = program.calls[index];
  auto line = std::back_inserter(out);
  fmt::format_to(line, "// Call {}: {}\n", index + 1, call.callee);
  for (const ArgumentLocal& local : call.locals) {
    fmt::format_to(line, "{} {};\n", type_text(local.shape), local.name);
    for (const ArgumentFill& fill : local.fills)
      fmt::format_to(line, "{} = {};\n", element_text(fill.element), operand_text(program, fill.value));
  }
  fmt::format_to(line, "const {} {} = {}({});\n", type_text(call.result_shape), call.result_name, call.callee,
                 join(call.arguments, ", "));
  for (const CallResultSlot& slot : program.call_results)
    if (slot.call == index) fmt::format_to(line, "const T {} = {};\n", slot.local_name, element_text(slot.element));
}

bool is_sin_or_cos(sym::Op op) { return op == sym::Op::Sin || op == sym::Op::Cos; }

bool same_operand(const Operand& a, const Operand& b) {
  return a.kind == b.kind && a.index == b.index && a.literal == b.literal;
}

/// Instruction `i` (a sin or cos) through the emitted kernel; when instruction i + 1 is its partner of
/// the same angle (the scheduler puts them adjacent), both come from one call. Returns how many
/// instructions were written.
std::size_t append_sin_cos(std::string& out, const Program& program, std::size_t i, bool may_pair) {
  const Instruction& first = program.instructions[i];
  const auto field = [](const Instruction& in) { return in.op == sym::Op::Sin ? "sin" : "cos"; };
  const auto name = [&](const Instruction& in) { return operand_text(program, {Operand::Kind::Temp, in.temp, 0.0}); };
  const std::string angle = operand_text(program, first.a);
  auto line = std::back_inserter(out);
  if (may_pair && i + 1 < program.instructions.size()) {
    const Instruction& second = program.instructions[i + 1];
    if (is_sin_or_cos(second.op) && second.op != first.op && same_operand(first.a, second.a)) {
      fmt::format_to(line, "const SinCos<T> sc{} = sin_cos({});\n", first.temp, angle);
      fmt::format_to(line, "const T {} = sc{}.{};\n", name(first), first.temp, field(first));
      fmt::format_to(line, "const T {} = sc{}.{};\n", name(second), first.temp, field(second));
      return 2;
    }
  }
  fmt::format_to(line, "const T {} = sin_cos({}).{};\n", name(first), angle, field(first));
  return 1;
}

/// The input angles that the program takes sin or cos of, each once, in order of first use.
std::vector<int> trig_input_angles(const Program& program) {
  std::vector<int> angles;
  for (const Instruction& in : program.instructions)
    if (is_sin_or_cos(in.op) && in.a.kind == Operand::Kind::Input &&
        std::find(angles.begin(), angles.end(), in.a.index) == angles.end())
      angles.push_back(in.a.index);
  return angles;
}

constexpr std::size_t kAnglesPerCall = 8;  // what sin_cos_each takes (templates/sin_cos.h.tmpl)

/// Where sin_cos_each put the sin or cos of input angle number `slot` of trig_input_angles.
std::string sin_cos_each_result(std::size_t slot, sym::Op op) {
  return fmt::format("sin_cos_{}.angle[{}].{}", slot / kAnglesPerCall, slot % kAnglesPerCall,
                     op == sym::Op::Sin ? "sin" : "cos");
}

/// sin_cos_each calls for all the input angles, eight at a time, ahead of the intermediates: the kernel
/// can run them side by side in vector lanes, and the compiler can overlap them with the
/// arithmetic that follows, whatever order the scheduler chose.
void append_sin_cos_each(std::string& out, const Program& program, const std::vector<int>& angles) {
  for (std::size_t first = 0; first < angles.size(); first += kAnglesPerCall) {
    std::vector<std::string> names;
    for (std::size_t i = first; i < std::min(angles.size(), first + kAnglesPerCall); ++i)
      names.push_back(operand_text(program, {Operand::Kind::Input, angles[i], 0.0}));
    fmt::format_to(std::back_inserter(out), "const auto sin_cos_{} = sin_cos_each({});\n", first / kAnglesPerCall,
                   join(names, ", "));
  }
}

std::string body_text(const FunctionSpec& spec, const Program& program, bool through_sin_cos) {
  std::string out;
  out.reserve(64 * (program.instructions.size() + program.inputs.size() + program.outputs.size()));
  auto line = std::back_inserter(out);
  for (const std::string& unused : program.unused_arguments) fmt::format_to(line, "static_cast<void>({});\n", unused);
  out += math_using_declarations(program, through_sin_cos);
  fmt::format_to(line, "// Inputs ({})\n", program.inputs.size());
  for (const InputSlot& in : program.inputs)
    fmt::format_to(line, "const T {} = {};\n", in.local_name, element_text(in.element));
  const std::vector<int> angles = through_sin_cos ? trig_input_angles(program) : std::vector<int>{};
  const bool each_at_once = angles.size() >= 2;
  if (each_at_once) append_sin_cos_each(out, program, angles);
  fmt::format_to(line, "// Intermediates ({})\n", program.instructions.size());
  std::size_t next_call = 0;
  const auto calls_before = [&](std::size_t position) {
    for (; next_call < program.calls.size() && program.calls[next_call].position == position; ++next_call)
      append_call(out, program, next_call);
  };
  for (std::size_t i = 0; i < program.instructions.size(); ++i) {
    calls_before(i);
    const Instruction& instruction = program.instructions[i];
    if (each_at_once && is_sin_or_cos(instruction.op) && instruction.a.kind == Operand::Kind::Input) {
      const auto slot = std::find(angles.begin(), angles.end(), instruction.a.index) - angles.begin();
      fmt::format_to(line, "const T {} = {};\n", operand_text(program, {Operand::Kind::Temp, instruction.temp, 0.0}),
                     sin_cos_each_result(static_cast<std::size_t>(slot), instruction.op));
      continue;
    }
    if (through_sin_cos && is_sin_or_cos(instruction.op)) {
      const bool call_between = next_call < program.calls.size() && program.calls[next_call].position == i + 1;
      i += append_sin_cos(out, program, i, !call_between) - 1;
      continue;
    }
    out += "const T ";
    append_operand(out, program, {Operand::Kind::Temp, program.instructions[i].temp, 0.0});
    out += " = ";
    append_expression(out, program, program.instructions[i]);
    out += ";\n";
  }
  calls_before(program.instructions.size());
  out += "// Outputs\n";
  const bool by_value = spec.outputs.size() == 1;
  if (by_value) fmt::format_to(line, "{} {};\n", type_text(spec.outputs[0].shape), spec.outputs[0].name);
  for (const OutputSlot& o : program.outputs)
    fmt::format_to(line, "{} = {};\n", element_text(o.element), operand_text(program, o.value));
  if (by_value) fmt::format_to(line, "return {};\n", spec.outputs[0].name);
  out.pop_back();  // the template supplies the final newline
  return out;
}

std::string parameter_list(const FunctionSpec& spec) {
  std::vector<std::string> params;
  for (const Argument& in : spec.inputs) params.push_back(fmt::format("const {}& {}", type_text(in.shape), in.name));
  if (spec.outputs.size() > 1)
    for (const Argument& out : spec.outputs) params.push_back(fmt::format("{}& {}", type_text(out.shape), out.name));
  return join(params, ", ");
}

std::string render_function(const FileSpec& file, const FunctionSpec& spec, const Program& program,
                            const Templates& templates) {
  const TemplateValues values{
      {"doc", doc_comment(spec, program)},
      {"prefix", file.scalar.empty() ? "template <typename T>\ninline" : "inline"},
      {"return_type", spec.outputs.size() == 1 ? type_text(spec.outputs[0].shape) : "void"},
      {"name", spec.name},
      {"parameters", parameter_list(spec)},
      {"body", body_text(spec, program, file.trig != Trig::library)},
  };
  return render(kFunctionTemplate, templates.function, values);
}

std::string render_struct(const StructSpec& spec, const Templates& templates) {
  std::vector<std::string> fields, defaults, visits;
  for (const StructField& f : spec.fields) {
    visits.push_back(fmt::format("visit(\"{0}\", p.{0});", f.name));
    const std::string type = type_text(f.rows * f.cols == 1 ? Shape{} : Shape{Shape::Kind::Matrix, f.rows, f.cols, {}});
    fields.push_back(fmt::format("{} {};  ///< {}", type, f.name, f.doc));
    std::vector<std::string> literals;  // Eigen's comma initializer reads row by row
    for (int r = 0; r < f.rows; ++r)
      for (int c = 0; c < f.cols; ++c)
        literals.push_back(literal_text(f.defaults[static_cast<std::size_t>(r + f.rows * c)]));
    defaults.push_back(f.defaults.size() == 1 ? fmt::format("p.{} = {};", f.name, literals[0])
                                              : fmt::format("p.{} << {};", f.name, join(literals, ", ")));
  }
  const TemplateValues values{
      {"doc", spec.doc},
      {"name", spec.name},
      {"defaults_function", spec.defaults_function},
      {"fields", join(fields, "\n")},
      {"default_values", join(defaults, "\n")},
      {"field_visits", join(visits, "\n")},
  };
  return render(kStructTemplate, templates.params_struct, values);
}

/// C++14 has no `namespace a::b {`: open and close each level.
std::pair<std::string, std::string> namespace_lines(const std::string& qualified) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t sep = qualified.find("::", start);
    parts.push_back(qualified.substr(start, sep == std::string::npos ? std::string::npos : sep - start));
    if (sep == std::string::npos) break;
    start = sep + 2;
  }
  std::vector<std::string> opens, closes;
  for (const std::string& p : parts) opens.push_back(fmt::format("namespace {} {{", p));
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) closes.push_back(fmt::format("}}  // namespace {}", *it));
  return {join(opens, " "), join(closes, "\n")};
}

bool uses_trig(const std::vector<Program>& programs) {
  for (const Program& program : programs)
    for (const Instruction& instruction : program.instructions)
      if (is_sin_or_cos(instruction.op)) return true;
  return false;
}

/// The sin_cos kernel, with the float and double overloads that call the standard library under
/// Trig::automatic, or those that evaluate many angles on vector lanes under Trig::kernel.
std::string sin_cos_text(Trig trig, const Templates& templates) {
  const std::string scalar_overloads =
      trig == Trig::automatic ? "\n" + render(kSinCosScalarTemplate, templates.sin_cos_scalar, {}) : "";
  const std::string lane_overloads =
      trig == Trig::kernel ? "\n\n" + render(kSinCosLanesTemplate, templates.sin_cos_lanes, {}) : "";
  return render(kSinCosTemplate, templates.sin_cos,
                {{"scalar_overloads", scalar_overloads}, {"lane_overloads", lane_overloads}}) +
         "\n";
}

}  // namespace

std::string op_count_summary(const OpStats& s) {
  return fmt::format("Operations after CSE: {} (add/sub {}, mul {}, div {}, sqrt {}, sin/cos {}, neg/copysign {}).",
                     s.total(), s.adds, s.muls, s.divs, s.sqrts, s.trig, s.other);
}

GeneratedFile emit_header(const FileSpec& file, const std::vector<FunctionSpec>& specs,
                          const std::vector<Program>& programs, const Templates& templates) {
  FLIGHTSIM_CHECK(specs.size() == programs.size(), "emit_header: one program per spec");
  std::vector<std::string> functions, structs;
  for (std::size_t i = 0; i < specs.size(); ++i)
    functions.push_back(render_function(file, specs[i], programs[i], templates));
  for (const StructSpec& s : file.structs) structs.push_back(render_struct(s, templates));
  const TemplateValues values{
      {"description", file.description},
      {"source", file.source},
      {"regenerate", file.regenerate},
      {"namespace_open", namespace_lines(file.namespace_name).first},
      {"namespace_close", namespace_lines(file.namespace_name).second},
      {"scalar_alias", file.scalar.empty() ? "" : fmt::format("using T = {};\n\n", file.scalar)},
      {"sin_cos", file.trig != Trig::library && uses_trig(programs) ? sin_cos_text(file.trig, templates) : ""},
      {"types", structs.empty() ? "" : join(structs, "\n") + "\n"},
      {"functions", join(functions, "\n\n")},
  };
  return {file.relative_path, render(kHeaderTemplate, templates.header, values)};
}

}  // namespace flightsim::codegen
