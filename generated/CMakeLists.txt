# The committed solvers (generated/flightsim/*.hpp) and how the build keeps them honest:
# - the build regenerates them into ${CMAKE_BINARY_DIR}/generated and compiles everything against that
#   fresh copy (FLIGHTSIM_REGENERATE=ON, the default);
# - ctest `generated.up_to_date` fails when the committed copy differs, naming the first differing line;
# - `cmake --build build --target update-generated` rewrites the committed copy (the only thing that
#   writes into the source tree).
set(FLIGHTSIM_GENERATED_HEADERS
  flightsim/default_solver.hpp
  flightsim/solver.hpp
  flightsim/linear_solve.hpp
)
set(FLIGHTSIM_TEMPLATE_FILES
  ${PROJECT_SOURCE_DIR}/templates/header.h.tmpl
  ${PROJECT_SOURCE_DIR}/templates/function.h.tmpl
  ${PROJECT_SOURCE_DIR}/templates/struct.h.tmpl
)

add_library(flightsim_generated INTERFACE)
add_library(flightsim::generated ALIAS flightsim_generated)
target_link_libraries(flightsim_generated INTERFACE Eigen3::Eigen)

if(FLIGHTSIM_REGENERATE)
  set(fresh ${CMAKE_BINARY_DIR}/generated)
  list(TRANSFORM FLIGHTSIM_GENERATED_HEADERS PREPEND ${fresh}/ OUTPUT_VARIABLE fresh_headers)
  add_custom_command(
    OUTPUT ${fresh}/generated.stamp
    BYPRODUCTS ${fresh_headers}
    COMMAND flightsim-codegen --out ${fresh} --prune --templates ${PROJECT_SOURCE_DIR}/templates
    COMMAND ${CMAKE_COMMAND} -E touch ${fresh}/generated.stamp
    DEPENDS flightsim-codegen ${FLIGHTSIM_TEMPLATE_FILES}
    COMMENT "Generating the flight-simulator solvers"
    VERBATIM)
  add_custom_target(flightsim_generate DEPENDS ${fresh}/generated.stamp)
  add_dependencies(flightsim_generated flightsim_generate)
  target_include_directories(flightsim_generated INTERFACE ${fresh})
else()
  target_include_directories(flightsim_generated INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

if(TARGET flightsim-codegen)
  add_custom_target(update-generated
    COMMAND flightsim-codegen --out ${CMAKE_CURRENT_SOURCE_DIR} --prune --templates ${PROJECT_SOURCE_DIR}/templates
    COMMENT "Rewriting the committed generated/ from the generator"
    VERBATIM)
endif()
