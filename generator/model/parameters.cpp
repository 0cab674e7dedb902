// flightsim::model - parameter table, symbolic and constant parameter sets.
#include "generator/model/parameters.h"

#include <fmt/format.h>

namespace flightsim::model {
namespace {

using sym::Expr;

/// Flattens a parameter file into the values of parameter_fields(), in the same order.
std::vector<std::vector<double>> field_values(const params::Params& p) {
  const auto inertia = [](const params::InertiaEntries& i) { return std::vector<double>(i.begin(), i.end()); };
  const params::LegLimits limits = p.limits.value_or(params::LegLimits{0.0, 0.0});
  return {{p.n1}, {p.m1}, {p.n2}, {p.m2}, {p.h}, {p.gravity}, {p.platform_mass}, inertia(p.platform_inertia),
          {p.center_offset.begin(), p.center_offset.end()},
          {p.rings[0].mass}, inertia(p.rings[0].inertia), {p.rings[1].mass}, inertia(p.rings[1].inertia),
          {p.rings[2].mass}, inertia(p.rings[2].inertia), {limits.leg_min}, {limits.leg_max}};
}

/// Symmetric tensor from [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (entries of the tensor itself, MODEL.md).
sym::Matrix3 inertia_tensor(sym::Graph& g, const std::vector<Expr>& e) {
  return sym::Matrix3(g, {e[0], e[3], e[4], e[3], e[1], e[5], e[4], e[5], e[2]});
}

/// Builds ModelParameters from one expression list per field.
ModelParameters assemble(sym::Graph& g, const std::vector<std::vector<Expr>>& f) {
  return ModelParameters{f[0][0], f[1][0], f[2][0], f[3][0], f[4][0], f[5][0], f[6][0],
                         inertia_tensor(g, f[7]), sym::Vector3(g, {f[8][0], f[8][1], f[8][2]}),
                         {f[9][0], f[11][0], f[13][0]},
                         {inertia_tensor(g, f[10]), inertia_tensor(g, f[12]), inertia_tensor(g, f[14])}};
}

}  // namespace

std::vector<ParameterField> parameter_fields() {
  return {
      {"n1", 1, "platform hexagon long side (m)"},
      {"m1", 1, "platform hexagon short side (m)"},
      {"n2", 1, "base hexagon long side (m)"},
      {"m2", 1, "base hexagon short side (m)"},
      {"h", 1, "home height of the platform centre A above B (m)"},
      {"gravity", 1, "gravitational acceleration g0 (m/s^2); gravity is (0, 0, -g0)"},
      {"platform_mass", 1, "platform mass m0 (kg)"},
      {"platform_inertia", 6, "platform inertia about A, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)"},
      {"center_offset", 3, "turntable centre C in the platform frame, d (m)"},
      {"outer_mass", 1, "outer ring mass (kg)"},
      {"outer_inertia", 6, "outer ring inertia about C, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)"},
      {"middle_mass", 1, "middle ring mass (kg)"},
      {"middle_inertia", 6, "middle ring inertia about C, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)"},
      {"inner_mass", 1, "inner ring (cabin) mass (kg)"},
      {"inner_inertia", 6, "inner ring inertia about C, [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)"},
      {"leg_min", 1, "shortest allowed leg length (m); not used by the solver functions"},
      {"leg_max", 1, "longest allowed leg length (m); not used by the solver functions"},
  };
}

SymbolicParameters symbolic_parameters(sym::Graph& graph) {
  std::vector<std::vector<Expr>> fields;
  codegen::Argument argument{"params", "Params<T>", "all model parameters (see Params)", "SI", {}, {}, {}};
  for (const ParameterField& field : parameter_fields()) {
    std::vector<Expr> elements;
    for (int k = 0; k < field.size; ++k) {
      const std::string name = field.size == 1 ? field.name : fmt::format("{}_{}", field.name, k);
      elements.push_back(sym::symbol(graph, name));
      argument.elements.push_back(elements.back().id());
      argument.element_names.push_back(name);
      argument.element_access.push_back(field.size == 1 ? fmt::format("params.{}", field.name)
                                                        : fmt::format("params.{}({})", field.name, k));
    }
    fields.push_back(elements);
  }
  return {assemble(graph, fields), argument};
}

ModelParameters constant_parameters(sym::Graph& graph, const params::Params& params) {
  std::vector<std::vector<Expr>> fields;
  for (const std::vector<double>& values : field_values(params)) {
    std::vector<Expr> elements;
    for (const double v : values) elements.push_back(sym::constant(graph, v));
    fields.push_back(elements);
  }
  return assemble(graph, fields);
}

codegen::StructSpec params_struct(const params::Params& defaults) {
  codegen::StructSpec spec{"Params", "Every value of a parameter file (INTERFACE.md), SI units.", "default_params", {}};
  const auto values = field_values(defaults);
  const auto fields = parameter_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const ParameterField& f = fields[i];
    spec.fields.push_back({f.name, f.size == 1 ? "T" : fmt::format("Vec<T, {}>", f.size), f.doc, values[i]});
  }
  return spec;
}

}  // namespace flightsim::model
