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

sym::Vector3 vector_at(sym::Graph& g, const std::vector<Expr>& e, std::size_t first) {
  return sym::Vector3(g, {e.at(first), e.at(first + 1), e.at(first + 2)});
}

/// Ring k's field names are its position's: outer, middle, inner.
constexpr std::array<std::string_view, params::kMaxRings> kRingFieldPrefix = {"outer", "middle", "inner"};

/// Names of the optional limits, in LimitParameters' order.
constexpr std::array<std::string_view, 4> kOptionalLimits = {"base_joint_angle", "platform_joint_angle", "leg_diameter",
                                                             "max_condition"};

/// Six axes from `field` if the table has it, else the MODEL.md default `fallback` for every hinge.
std::array<sym::Vector3, 6> hinge_axes(sym::Graph& g, const FieldExprs& f, std::string_view field, double fallback_z) {
  std::array<sym::Vector3, 6> out{sym::Vector3(g), sym::Vector3(g), sym::Vector3(g),
                                  sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)};
  const auto found = f.find(field);
  for (std::size_t i = 0; i < 6; ++i)
    out[i] = found != f.end()
                 ? vector_at(g, found->second, 3 * i)
                 : sym::Vector3(g, {sym::constant(g, 0.0), sym::constant(g, 0.0), sym::constant(g, fallback_z)});
  return out;
}

/// The workspace limits: `stated(name)` says whether an optional limit takes part (runtime inputs:
/// always, a value of 0 leaves it out at run time).
template <typename Stated>
LimitParameters limit_parameters(sym::Graph& g, const FieldExprs& f, bool runtime_inputs, Stated stated) {
  const auto optional = [&](std::string_view name) -> std::optional<Expr> {
    const auto found = f.find(name);
    if (found == f.end() || !stated(name)) return std::nullopt;
    return found->second.at(0);
  };
  return {f.find("leg_min")->second.at(0),
          f.find("leg_max")->second.at(0),
          optional(kOptionalLimits[0]),
          optional(kOptionalLimits[1]),
          optional(kOptionalLimits[2]),
          optional(kOptionalLimits[3]),
          hinge_axes(g, f, "base_hinge_axes", 1.0),
          hinge_axes(g, f, "platform_hinge_axes", -1.0),
          runtime_inputs};
}

/// Builds ModelParameters for `ring_count` rings from the fields the model reads.
ModelParameters assemble(sym::Graph& g, const FieldExprs& f, std::size_t ring_count) {
  const auto values = [&f](std::string_view name) -> const std::vector<Expr>& { return f.find(name)->second; };
  const auto scalar = [&values](std::string_view name) { return values(name).at(0); };
  const auto vector = [&g, &values](std::string_view name) { return vector_at(g, values(name), 0); };
  const auto tensor = [&g, &values](std::string_view name) { return inertia_tensor(g, values(name)); };
  const auto points = [&g, &values](std::string_view name) {
    std::array<sym::Vector3, 6> out{sym::Vector3(g), sym::Vector3(g), sym::Vector3(g),
                                    sym::Vector3(g), sym::Vector3(g), sym::Vector3(g)};
    for (std::size_t i = 0; i < 6; ++i) out[i] = vector_at(g, values(name), 3 * i);
    return out;
  };
  ModelParameters p{points("base_hinges"),
                    points("platform_hinges"),
                    scalar("h"),
                    scalar("gravity"),
                    {scalar("platform_mass"), tensor("platform_inertia"), vector("platform_com_offset")},
                    vector("center_offset"),
                    {},
                    std::nullopt};
  for (std::size_t k = 0; k < ring_count; ++k) {
    const auto name = [k](std::string_view what) { return fmt::format("{}_{}", kRingFieldPrefix[k], what); };
    p.rings.push_back(
        {vector(name("axis")), {scalar(name("mass")), tensor(name("inertia")), vector(name("com_offset"))}});
  }
  return p;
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

SymbolicParameters symbolic_parameters(sym::Graph& graph, std::size_t ring_count) {
  FieldExprs fields;
  codegen::Argument argument{
      "params", codegen::struct_shape("Params"), "all model parameters (see Params)", "SI", {}, {}, {}};
  for (const params::Field* field : params::solver_fields(ring_count)) {
    std::vector<Expr>& elements = fields[field->name];
    for (int k = 0; k < field->size; ++k) {
      const std::string name = element_name(*field, k);
      elements.push_back(sym::symbol(graph, name));
      argument.elements.push_back(elements.back().id());
      argument.element_names.push_back(name);
      argument.positions.push_back(
          {0, 0, std::string(field->name), field->size == 1 ? std::nullopt : std::optional(k)});
    }
  }
  ModelParameters values = assemble(graph, fields, ring_count);
  values.limits = limit_parameters(graph, fields, true, [](std::string_view) { return true; });
  return {std::move(values), argument};
}

ModelParameters constant_parameters(sym::Graph& graph, const params::Params& params) {
  FieldExprs fields;
  for (const params::Field* field : params::solver_fields(params.rings.size())) {
    std::vector<Expr>& elements = fields[field->name];
    for (const double v : field_values(params, *field)) elements.push_back(sym::constant(graph, v));
  }
  ModelParameters values = assemble(graph, fields, params.rings.size());
  if (params.limits)
    values.limits = limit_parameters(
        graph, fields, false, [&params](std::string_view name) { return !params::values(params, name).empty(); });
  return values;
}

codegen::StructSpec params_struct(const params::Params& defaults) {
  codegen::StructSpec spec{
      "Params", "Every value of a parameter file (docs/parameters.md), SI units.", "default_params", {}};
  for (const params::Field* f : params::solver_fields(defaults.rings.size())) {
    // A point list is a 3 x N matrix, one point per column (the values' order is then column-major).
    const bool points = f->shape == params::Shape::PointList;
    spec.fields.push_back({std::string(f->name), points ? 3 : f->size, points ? f->size / 3 : 1, std::string(f->doc),
                           field_values(defaults, *f)});
  }
  return spec;
}

}  // namespace flightsim::model
