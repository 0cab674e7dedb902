// flightsim::codegen - whole generated headers from file specs, scheduled programs and templates.
//
// emit_header is a pure function: the same specs, programs and template texts always give the same
// bytes (no timestamps, no absolute paths, no dependence on hash order or pointer values).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "generator/codegen/function_spec.h"
#include "generator/codegen/schedule.h"

namespace flightsim::codegen {

/// One field of the emitted parameter struct.
struct StructField {
  std::string name;              ///< e.g. h
  int rows = 1, cols = 1;        ///< 1 x 1: a scalar; N x 1: a vector; else a matrix
  std::string doc;               ///< one line incl. units
  std::vector<double> defaults;  ///< rows * cols values, column-major (element (r, c) at r + rows * c)
};

/// A plain aggregate struct templated on T, plus a function returning its default values.
struct StructSpec {
  std::string name;  ///< e.g. Params
  std::string doc;
  std::string defaults_function;  ///< e.g. default_params
  std::vector<StructField> fields;
};

/// How the emitted functions compute sin and cos (flightsim-codegen --trig).
enum class Trig {
  kernel,     ///< through sin_cos(): the branch-free kernel for every scalar type (the default)
  automatic,  ///< through sin_cos(): the standard library's for float and double, the kernel for packets
  library,    ///< std::sin and std::cos, called unqualified; no kernel in the header
};

struct FileSpec {
  std::string relative_path;   ///< e.g. flightsim/solver.hpp
  std::string namespace_name;  ///< e.g. flightsim::gen
  std::string description;     ///< first line of the preamble
  std::string source;          ///< what it was generated from (no absolute paths)
  std::string scalar;          ///< "" = functions templated on T; "float"/"double" = fixed scalar
  std::vector<StructSpec> structs;
  std::string regenerate;  ///< how to regenerate this header: comment text after "Do not edit."
  Trig trig = Trig::kernel;
  Schedule schedule = Schedule::latency;  ///< the statements' order (flightsim-codegen --schedule)
};

/// Everything one header is generated from: the functions, in emission order (a callee before its
/// callers), over the graph that holds their nodes.
struct HeaderFunctions {
  FileSpec file;
  sym::Graph graph;
  std::vector<FunctionSpec> functions;
  std::vector<FunctionSpec> report_only;  ///< scheduled for their operation counts, not emitted
};

/// The template files, one per Templates member; CMake's copy of the list is FLIGHTSIM_TEMPLATE_NAMES.
inline constexpr const char* kHeaderTemplate = "header.h.tmpl";
inline constexpr const char* kFunctionTemplate = "function.h.tmpl";
inline constexpr const char* kStructTemplate = "struct.h.tmpl";
inline constexpr const char* kSinCosTemplate = "sin_cos.h.tmpl";
inline constexpr const char* kSinCosScalarTemplate = "sin_cos_scalar.h.tmpl";
inline constexpr const char* kSinCosLanesTemplate = "sin_cos_lanes.h.tmpl";
inline constexpr std::array<const char*, 6> kTemplateFiles = {
    kHeaderTemplate, kFunctionTemplate, kStructTemplate, kSinCosTemplate, kSinCosScalarTemplate, kSinCosLanesTemplate};

/// The texts of the templates in templates/ (see load_templates in output.h).
struct Templates {
  std::string header;          ///< header.h.tmpl
  std::string function;        ///< function.h.tmpl
  std::string params_struct;   ///< struct.h.tmpl
  std::string sin_cos;         ///< sin_cos.h.tmpl
  std::string sin_cos_scalar;  ///< sin_cos_scalar.h.tmpl
  std::string sin_cos_lanes;   ///< sin_cos_lanes.h.tmpl
};

struct GeneratedFile {
  std::string relative_path;
  std::string text;
};

/// The doc comment line with a program's operation counts (also used by --report).
std::string op_count_summary(const OpStats& stats);

/// Renders one header. `specs[i]` is the spec that `programs[i]` was scheduled from.
GeneratedFile emit_header(const FileSpec& file, const std::vector<FunctionSpec>& specs,
                          const std::vector<Program>& programs, const Templates& templates);

}  // namespace flightsim::codegen
