# GiNaC peer: the generate_ginac_solver program (kept out of bin/) runs at build time; INTERFACE target
# flightsim_peer_ginac exposes ${CMAKE_BINARY_DIR}/peers/ginac/ginac_solver.hpp as
# "peers/ginac/ginac_solver.hpp".

find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(GINAC QUIET IMPORTED_TARGET ginac)
endif()
if(NOT GINAC_FOUND)
  message(STATUS "libginac not found: the GiNaC peer is skipped (apt-get install libginac-dev)")
  return()
endif()

set(out_dir ${CMAKE_BINARY_DIR}/peers/ginac)
add_executable(generate_ginac_solver
  generate_ginac_solver.cpp
  ginac_cse.cpp
  ginac_model.cpp
)
set_target_properties(generate_ginac_solver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${out_dir})
target_include_directories(generate_ginac_solver PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(generate_ginac_solver PRIVATE PkgConfig::GINAC nlohmann_json::nlohmann_json)
target_compile_features(generate_ginac_solver PRIVATE cxx_std_20)
flightsim_set_warnings(generate_ginac_solver)

add_custom_command(
  OUTPUT ${out_dir}/ginac_solver.hpp ${out_dir}/ginac_ops.json
  COMMAND generate_ginac_solver --out ${out_dir} ${FLIGHTSIM_PEER_PARAMS_ARGS}
  DEPENDS generate_ginac_solver ${FLIGHTSIM_PEER_PARAMS_FILE}
  COMMENT "GiNaC peer: deriving and CSE'ing the solver"
  VERBATIM)
add_custom_target(flightsim_peer_ginac_header DEPENDS ${out_dir}/ginac_solver.hpp)

add_library(flightsim_peer_ginac INTERFACE)
add_library(flightsim::peer_ginac ALIAS flightsim_peer_ginac)
add_dependencies(flightsim_peer_ginac flightsim_peer_ginac_header)
target_include_directories(flightsim_peer_ginac INTERFACE ${CMAKE_BINARY_DIR})
target_link_libraries(flightsim_peer_ginac INTERFACE Eigen3::Eigen)
target_compile_definitions(flightsim_peer_ginac INTERFACE FLIGHTSIM_HAVE_GINAC_PEER=1)
