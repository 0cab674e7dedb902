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
                    {}};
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
  return {assemble(graph, fields, ring_count), argument};
}

ModelParameters constant_parameters(sym::Graph& graph, const params::Params& params) {
  FieldExprs fields;
  for (const params::Field* field : params::solver_fields(params.rings.size())) {
    std::vector<Expr>& elements = fields[field->name];
    for (const double v : field_values(params, *field)) elements.push_back(sym::constant(graph, v));
  }
  return assemble(graph, fields, params.rings.size());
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
