// flightsim::codegen - argument construction helpers.
#include "generator/codegen/function_spec.h"

#include <fmt/format.h>

#include "generator/sym/check.h"

namespace flightsim::codegen {

Shape struct_shape(std::string name) {
  Shape shape;
  shape.kind = Shape::Kind::Struct;
  shape.struct_name = std::move(name);
  return shape;
}

Argument eigen_argument(std::string name, int rows, int cols, std::vector<sym::ExprId> elements, std::string doc,
                        std::string units, std::vector<std::string> element_names) {
  FLIGHTSIM_CHECK(elements.size() == static_cast<std::size_t>(rows * cols), "eigen_argument: shape mismatch");
  Argument arg;
  arg.shape = {Shape::Kind::Matrix, rows, cols, {}};
  for (int k = 0; k < rows * cols; ++k) {
    arg.positions.push_back({k / cols, k % cols, {}, {}});
    if (element_names.empty()) arg.element_names.push_back(fmt::format("{}_{}", name, k));
  }
  if (!element_names.empty()) {
    FLIGHTSIM_CHECK(element_names.size() == elements.size(), "eigen_argument: one name per element");
    arg.element_names = std::move(element_names);
  }
  arg.name = std::move(name);
  arg.elements = std::move(elements);
  arg.doc = std::move(doc);
  arg.units = std::move(units);
  return arg;
}

Argument scalar_argument(std::string name, sym::ExprId element, std::string doc, std::string units) {
  Argument arg{std::move(name), {}, std::move(doc), std::move(units), {element}, {Position{}}, {}};
  arg.element_names.push_back(arg.name + "_0");
  return arg;
}

}  // namespace flightsim::codegen
