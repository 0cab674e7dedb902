# The generator: expression graph (sym), code generation (codegen), the model, and the CLI.
# Layers depend one way: sym <- codegen <- model <- flightsim-codegen.

add_library(flightsim_sym STATIC
  sym/op.cpp
  sym/graph.cpp
  sym/expr.cpp
  sym/rotation.cpp
  sym/traversal.cpp
  sym/differentiate.cpp
  sym/evaluate.cpp
  sym/substitute.cpp
  sym/simplify.cpp
  sym/linear_solve.cpp
  sym/branch_free.cpp
  sym/geometry_branch_free.cpp
  sym/print.cpp
)
add_library(flightsim::sym ALIAS flightsim_sym)
target_include_directories(flightsim_sym PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(flightsim_sym PUBLIC cxx_std_20)
target_link_libraries(flightsim_sym PRIVATE fmt::fmt)
flightsim_set_warnings(flightsim_sym)

add_library(flightsim_codegen STATIC
  codegen/function_spec.cpp
  codegen/arguments.cpp
  codegen/linear_solve_specs.cpp
  codegen/struct_input.cpp
  codegen/list_schedule.cpp
  codegen/schedule.cpp
  codegen/cpp_printer.cpp
  codegen/template.cpp
  codegen/emit.cpp
  codegen/output.cpp
)
add_library(flightsim::codegen ALIAS flightsim_codegen)
target_link_libraries(flightsim_codegen PUBLIC flightsim_sym PRIVATE fmt::fmt)
flightsim_set_warnings(flightsim_codegen)

add_library(flightsim_model STATIC
  model/parameters.cpp
  model/coordinates.cpp
  model/rotation.cpp
  model/geometry.cpp
  model/kinematics.cpp
  model/assembly_mode.cpp
  model/workspace_margin.cpp
  model/dynamics.cpp
  model/catalog.cpp
)
add_library(flightsim::model ALIAS flightsim_model)
target_link_libraries(flightsim_model PUBLIC flightsim_codegen flightsim_params PRIVATE fmt::fmt)
flightsim_set_warnings(flightsim_model)

add_executable(flightsim-codegen main.cpp templates_location.cpp)
add_executable(flightsim::flightsim-codegen ALIAS flightsim-codegen)
target_link_libraries(flightsim-codegen PRIVATE flightsim_model CLI11::CLI11 fmt::fmt)
flightsim_set_warnings(flightsim-codegen)

# The generator reads its templates from ../share/flightsim/templates next to its own binary, the
# layout of an installed prefix (cmake/FlightsimInstall.cmake). The build tree gets the same layout
# (configure_file re-copies a template when it changes), so no source path is compiled in and a
# moved build or install keeps working.
set(flightsim_build_templates ${PROJECT_BINARY_DIR}/share/flightsim/templates)
foreach(name IN LISTS FLIGHTSIM_TEMPLATE_NAMES)
  configure_file(${PROJECT_SOURCE_DIR}/templates/${name} ${flightsim_build_templates}/${name} COPYONLY)
endforeach()
flightsim_set_templates(flightsim-codegen ${flightsim_build_templates})
