// flightsim-codegen: writes, checks or reports the generated solvers.
//
// Exit status: 0 success; 1 --check found stale files; 2 bad usage or input (message names it);
// 3 an internal error (a broken invariant: a bug in flightsim-codegen, not in the input).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "generator/codegen/emit.h"
#include "generator/codegen/error.h"
#include "generator/codegen/output.h"
#include "generator/codegen/schedule.h"
#include "generator/model/catalog.h"
#include "generator/sym/check.h"
#include "generator/templates_location.h"

namespace {

namespace codegen = flightsim::codegen;

constexpr int kInternalErrorExit = 3;

struct Options {
  std::string out_dir, check_dir, templates_dir = flightsim::generator::default_templates_dir(), config,
                                  name = "solver", namespace_name = "flightsim::gen_custom", scalar = "template",
                                  trig = "inline", schedule = "latency";
  std::vector<std::string> functions;
  bool report = false, prune = false, parameterized = false;
};

/// Operation counts of one scheduled function (for --report and the docs).
struct ReportRow {
  std::string file;
  std::string function;
  codegen::OpStats stats;
};

struct Generated {
  std::vector<codegen::GeneratedFile> files;
  std::vector<ReportRow> report;
};

/// Schedules every function of every header and renders the headers; with `report`, also the
/// report-only functions (scheduled for their operation counts alone).
Generated schedule_and_emit(const std::vector<codegen::HeaderFunctions>& headers, const codegen::Templates& templates,
                            bool report) {
  Generated out;
  for (const codegen::HeaderFunctions& header : headers) {
    const std::string& file = header.file.relative_path;
    const std::vector<codegen::Program> programs =
        codegen::build_programs(header.graph, header.functions, header.file.schedule);
    for (std::size_t i = 0; i < programs.size(); ++i)
      out.report.push_back({file, header.functions[i].name, programs[i].stats});
    out.files.push_back(codegen::emit_header(header.file, header.functions, programs, templates));
    if (!report) continue;
    for (const codegen::FunctionSpec& spec : header.report_only)
      out.report.push_back({file + " (not emitted)", spec.name,
                            codegen::build_program(header.graph, spec, {}, header.file.schedule).stats});
  }
  return out;
}

void print_report(const Generated& output) {
  fmt::print("{:<45} {:<24} {:>7} {:>7} {:>7} {:>5} {:>5} {:>7} {:>7}\n", "file", "function", "add/sub", "mul", "div",
             "sqrt", "trig", "other", "total");
  for (const auto& r : output.report) {
    fmt::print("{:<45} {:<24} {:>7} {:>7} {:>7} {:>5} {:>5} {:>7} {:>7}\n", r.file, r.function, r.stats.adds,
               r.stats.muls, r.stats.divs, r.stats.sqrts, r.stats.trig, r.stats.other, r.stats.total());
  }
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// --namespace becomes C++ and --name a file name: reject what would not compile or would leave --out.
void check_names(const Options& o) {
  for (std::size_t start = 0;;) {
    const std::size_t sep = o.namespace_name.find("::", start);
    const std::string part = o.namespace_name.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
    if (!is_identifier(part)) {
      throw codegen::Error("--namespace '" + o.namespace_name + "': '" + part +
                           "' is not a C++ identifier (expected e.g. acme::rig)");
    }
    if (sep == std::string::npos) break;
    start = sep + 2;
  }
  if (!is_identifier(o.name)) {
    throw codegen::Error("--name '" + o.name + "': expected a C identifier-like file name without folders or .hpp");
  }
}

codegen::Trig trig_mode(const std::string& option) {
  if (option == "auto") return codegen::Trig::automatic;
  if (option == "std") return codegen::Trig::library;
  return codegen::Trig::kernel;
}

/// The headers to generate: the committed ones, or one solver for --config.
std::vector<codegen::HeaderFunctions> headers_for(const Options& o) {
  if (o.config.empty()) return flightsim::model::committed_headers();
  const flightsim::params::Params params = flightsim::params::load_params_file(o.config);
  const std::string file_name = std::filesystem::path(o.config).filename().string();
  // True for the user's header: their own parameter file and this command, never our update-generated.
  const std::string regenerate = fmt::format(
      "To regenerate, edit {} and rebuild (flightsim_generate_solver() reruns the\n"
      "// generator), or run\n"
      "//   flightsim-codegen --config {} --name {} --namespace {} --scalar {}{}{}{}{} --out <dir>",
      file_name, file_name, o.name, o.namespace_name, o.scalar, o.parameterized ? " --parameterized" : "",
      o.trig == "inline" ? "" : " --trig " + o.trig, o.schedule == "latency" ? "" : " --schedule " + o.schedule,
      o.functions.empty() ? "" : fmt::format(" --functions {}", fmt::join(o.functions, ",")));
  std::vector<codegen::HeaderFunctions> headers;
  headers.push_back(flightsim::model::solver_header(
      {o.name + ".hpp", o.namespace_name, o.scalar == "template" ? "" : o.scalar, o.parameterized, params,
       fmt::format("generator/model with the parameters of {}", file_name), regenerate, trig_mode(o.trig),
       o.schedule == "size" ? codegen::Schedule::size : codegen::Schedule::latency, o.functions}));
  return headers;
}

int run(const Options& o) {
  check_names(o);
  const codegen::Templates templates = codegen::load_templates(o.templates_dir);
  const Generated output = schedule_and_emit(headers_for(o), templates, o.report);
  if (o.report) print_report(output);
  if (!o.out_dir.empty()) {
    codegen::write_if_changed(o.out_dir, output.files);
    if (o.prune) codegen::remove_stale(o.out_dir, output.files);
  }
  if (!o.check_dir.empty()) {
    const std::string problems = codegen::check_up_to_date(o.check_dir, output.files);
    if (!problems.empty()) {
      std::cerr << "flightsim-codegen: " << o.check_dir << " is not up to date:\n"
                << problems
                << (o.config.empty() ? "Run `cmake --build build --target update-generated` to rewrite it.\n"
                                     : "Run the same command with --out instead of --check to rewrite it.\n");
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "flightsim-codegen: generates branch-free C++ solvers (Eigen only) for the 9-DOF flight simulator.\n"
      "Without --config it produces exactly the headers committed under generated/."};
  Options o;
  app.add_option("--out", o.out_dir, "Write the generated headers under DIR (only changed files are touched)");
  app.add_option("--check", o.check_dir,
                 "Compare with the headers under DIR; exit 1 and show the first "
                 "differing line if any is missing, extra or stale");
  app.add_flag("--report", o.report, "Print the operation counts per function (after CSE)");
  app.add_flag("--prune", o.prune, "With --out: delete *.hpp files in the output folders that are no longer produced");
  app.add_option("--templates", o.templates_dir,
                 fmt::format("Folder with {} (default: ../share/flightsim/templates next to this program, here {})",
                             fmt::join(codegen::kTemplateFiles, ", "), o.templates_dir))
      ->check(CLI::ExistingDirectory);
  app.add_option("--config", o.config, "Parameter file (JSON; keys in docs/parameters.md): generate one solver for it")
      ->check(CLI::ExistingFile);
  app.add_option("--name", o.name, "With --config: header file name without .hpp (default: solver)");
  app.add_option("--namespace", o.namespace_name, "With --config: C++ namespace (default: flightsim::gen_custom)");
  app.add_option("--scalar", o.scalar, "With --config: template (functions templated on T), float or double")
      ->check(CLI::IsMember({"template", "float", "double"}));
  app.add_option("--trig", o.trig,
                 "With --config: how sin and cos are computed. inline (default): one branch-free kernel "
                 "emitted into the header, for every scalar type (constant time; SIMD packets give the scalar "
                 "call's bits); auto: the standard library's for float and double (faster for one call at a "
                 "time), the kernel for other types such as packets; std: std::sin and std::cos only")
      ->check(CLI::IsMember({"auto", "inline", "std"}));
  app.add_option("--schedule", o.schedule,
                 "With --config: the order of each function's statements. latency (default): where a function "
                 "has more operations than an out-of-order core's window (320), the longest remaining chain of "
                 "dependent operations first, for PCs (inverse_dynamics 192 -> 182 ns and forward_kinematics "
                 "1038 -> 1001 ns on the project's x86 machine; on a Cortex-M4F the default solver takes 670 bytes "
                 "less flash than with size); size: depth first from the outputs, fewer values live at once. The "
                 "values are the same up to the compiler's multiply-add fusion")
      ->check(CLI::IsMember({"latency", "size"}));
  app.add_flag("--parameterized", o.parameterized,
               "With --config: keep parameters a runtime Params<T> input (its defaults from the file)");
  app.add_option("--functions", o.functions,
                 "With --config: emit only these functions (comma-separated) and the functions they call. Also "
                 "names the workspace scan kernels stroke_margin, geometric_margin and inverse_condition, which "
                 "are emitted only on request (default: every other function)")
      ->delimiter(',');
  try {
    app.parse(argc, argv);
    if (o.out_dir.empty() && o.check_dir.empty() && !o.report) {
      throw CLI::ValidationError("nothing to do: give --out DIR, --check DIR or --report");
    }
    if (!o.functions.empty() && o.config.empty())
      throw CLI::ValidationError("--functions needs --config: the committed headers always hold every function");
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    return run(o);
  } catch (const codegen::Error& e) {
    std::cerr << "flightsim-codegen: " << e.what() << "\n";
  } catch (const flightsim::sym::Error& e) {
    std::cerr << "flightsim-codegen: " << e.what() << "\n";
  } catch (const flightsim::params::InputError& e) {
    std::cerr << "flightsim-codegen: " << e.what() << "\n";
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "flightsim-codegen: " << e.what() << "\n";
  } catch (const flightsim::sym::InternalError& e) {
    std::cerr << "flightsim-codegen: internal error (please report it): " << e.what() << "\n";
    return kInternalErrorExit;
  }
  return 2;
}
