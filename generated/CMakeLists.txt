# The committed solvers (generated/flightsim/*.hpp) and how the build keeps them honest:
# - the build regenerates them into ${PROJECT_BINARY_DIR}/generated and compiles everything against that
#   fresh copy (FLIGHTSIM_REGENERATE=ON, the default);
# - ctest `generated.up_to_date` fails when the committed copy differs, naming the first differing line;
# - `cmake --build build --target update-generated` rewrites the committed copy (the only thing that
#   writes into the source tree).
set(FLIGHTSIM_GENERATED_HEADERS
  flightsim/default_solver.hpp
  flightsim/solver.hpp
  flightsim/linear_solve.hpp
)
get_target_property(flightsim_template_dir flightsim-codegen FLIGHTSIM_TEMPLATE_DIR)
get_target_property(flightsim_template_files flightsim-codegen FLIGHTSIM_TEMPLATE_FILES)

# What every generated header needs: Eigen and C++14. Solvers link this target rather than
# Eigen3::Eigen itself: a link name is resolved in the directory that made the target, so a parent
# project that add_subdirectory()s this repository needs no find_package(Eigen3) of its own.
add_library(flightsim_eigen INTERFACE)
add_library(flightsim::eigen ALIAS flightsim_eigen)
set_target_properties(flightsim_eigen PROPERTIES EXPORT_NAME eigen)
target_link_libraries(flightsim_eigen INTERFACE Eigen3::Eigen)
target_compile_features(flightsim_eigen INTERFACE cxx_std_14)

add_library(flightsim_generated INTERFACE)
add_library(flightsim::generated ALIAS flightsim_generated)
set_target_properties(flightsim_generated PROPERTIES EXPORT_NAME generated)
target_link_libraries(flightsim_generated INTERFACE flightsim_eigen)
# Installed: the committed copy under <prefix>/include (cmake/FlightsimInstall.cmake).
target_include_directories(flightsim_generated INTERFACE $<INSTALL_INTERFACE:include>)

if(FLIGHTSIM_REGENERATE)
  set(fresh ${PROJECT_BINARY_DIR}/generated)
  list(TRANSFORM FLIGHTSIM_GENERATED_HEADERS PREPEND ${fresh}/ OUTPUT_VARIABLE fresh_headers)
  add_custom_command(
    OUTPUT ${fresh}/generated.stamp
    BYPRODUCTS ${fresh_headers}
    COMMAND flightsim-codegen --out ${fresh} --prune --templates ${flightsim_template_dir}
    COMMAND ${CMAKE_COMMAND} -E touch ${fresh}/generated.stamp
    DEPENDS flightsim-codegen ${flightsim_template_files}
    COMMENT "Generating the flight-simulator solvers"
    VERBATIM)
  add_custom_target(flightsim_generate DEPENDS ${fresh}/generated.stamp)
  add_dependencies(flightsim_generated flightsim_generate)
  target_include_directories(flightsim_generated INTERFACE $<BUILD_INTERFACE:${fresh}>)
else()
  target_include_directories(flightsim_generated INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
endif()

# Only for this repository's own build: inside a user's project it would rewrite our source tree.
if(PROJECT_IS_TOP_LEVEL)
  add_custom_target(update-generated
    COMMAND flightsim-codegen --out ${CMAKE_CURRENT_SOURCE_DIR} --prune --templates ${flightsim_template_dir}
    COMMENT "Rewriting the committed generated/ from the generator"
    VERBATIM)
endif()
