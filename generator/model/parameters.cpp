// flightsim::model - symbolic and constant parameter sets, both read from the params field table.
#include "generator/model/parameters.h"

#include <map>

#include <fmt/format.h>

#include "params/fields.h"

namespace flightsim::model {
namespace {

using sym::Expr;

/// One expression list per parameter field, looked up by the field's name.
using FieldExprs = std::map<std::string_view, std::vector<Expr>, std::less<>>;

/// Symmetric tensor from [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (entries of the tensor itself, MODEL.md).
sym::Matrix3 inertia_tensor(sym::Graph& g, const std::vector<Expr>& e) {
  return sym::Matrix3(g, {e[0], e[3], e[4], e[3], e[1], e[5], e[4], e[5], e[2]});
}

/// Builds ModelParameters from the fields the model reads.
ModelParameters assemble(sym::Graph& g, const FieldExprs& f) {
  const auto scalar = [&f](std::string_view name) { return f.find(name)->second.at(0); };
  const auto tensor = [&g, &f](std::string_view name) { return inertia_tensor(g, f.find(name)->second); };
  const std::vector<Expr>& d = f.find("center_offset")->second;
  const std::array<Expr, 3> ring_mass{scalar("outer_mass"), scalar("middle_mass"), scalar("inner_mass")};
  return ModelParameters{scalar("n1"), scalar("m1"), scalar("n2"), scalar("m2"), scalar("h"), scalar("gravity"),
                         scalar("platform_mass"), tensor("platform_inertia"), sym::Vector3(g, {d[0], d[1], d[2]}),
                         ring_mass,
                         {tensor("outer_inertia"), tensor("middle_inertia"), tensor("inner_inertia")},
                         ring_mass[0] + ring_mass[1] + ring_mass[2]};
}

/// Symbol or local name of element k of `field`: the field name for a scalar, else name_k.
std::string element_name(const params::Field& field, int k) {
  return field.size == 1 ? std::string(field.name) : fmt::format("{}_{}", field.name, k);
}

/// The values of `field` in `p`; zeros for an absent optional section (no solver function reads them).
std::vector<double> field_values(const params::Params& p, const params::Field& field) {
  const std::span<const double> values = params::values(p, field.name);
  if (values.empty()) return std::vector<double>(static_cast<std::size_t>(field.size), 0.0);
  return {values.begin(), values.end()};
}

}  // namespace

SymbolicParameters symbolic_parameters(sym::Graph& graph) {
  FieldExprs fields;
  codegen::Argument argument{"params", "Params<T>", "all model parameters (see Params)", "SI", {}, {}, {}};
  for (const params::Field& field : params::fields()) {
    std::vector<Expr>& elements = fields[field.name];
    for (int k = 0; k < field.size; ++k) {
      const std::string name = element_name(field, k);
      elements.push_back(sym::symbol(graph, name));
      argument.elements.push_back(elements.back().id());
      argument.element_names.push_back(name);
      argument.element_access.push_back(field.size == 1 ? fmt::format("params.{}", field.name)
                                                        : fmt::format("params.{}({})", field.name, k));
    }
  }
  return {assemble(graph, fields), argument};
}

ModelParameters constant_parameters(sym::Graph& graph, const params::Params& params) {
  FieldExprs fields;
  for (const params::Field& field : params::fields()) {
    std::vector<Expr>& elements = fields[field.name];
    for (const double v : field_values(params, field)) elements.push_back(sym::constant(graph, v));
  }
  return assemble(graph, fields);
}

codegen::StructSpec params_struct(const params::Params& defaults) {
  codegen::StructSpec spec{"Params", "Every value of a parameter file (docs/parameters.md), SI units.", "default_params", {}};
  for (const params::Field& f : params::fields()) {
    spec.fields.push_back({std::string(f.name), f.size == 1 ? "T" : fmt::format("Vec<T, {}>", f.size),
                           std::string(f.doc), field_values(defaults, f)});
  }
  return spec;
}

}  // namespace flightsim::model
