# Tests: one Catch2 executable per area (see cmake/FlightsimHelpers.cmake), CLI tests via add_test.
add_library(flightsim_test_main OBJECT main.cpp)
target_link_libraries(flightsim_test_main PUBLIC Catch2::Catch2)
target_compile_features(flightsim_test_main PUBLIC cxx_std_20)

# @sym-tests
flightsim_add_catch_test(sym_test
  SOURCES sym/graph_test.cpp sym/differentiate_test.cpp sym/scaling_test.cpp sym/evaluate_test.cpp
          sym/substitute_test.cpp sym/simplify_test.cpp sym/linear_solve_test.cpp
  LIBRARIES flightsim_codegen Eigen3::Eigen)
# @codegen-tests
# @generated-tests
# @reference-tests
flightsim_add_catch_test(params_test
  SOURCES params/params_test.cpp
  LIBRARIES flightsim_params nlohmann_json::nlohmann_json)
flightsim_add_catch_test(reference_test
  SOURCES reference/reference_test.cpp reference/reference_dynamics_test.cpp reference/errata_test.cpp
          reference/solver_test.cpp
  LIBRARIES flightsim_runtime)
# @crosscheck-tests
# Generated vs reference vs physics; two solvers generated at build time from a committed parameter file.
flightsim_generate_solver(crosscheck_offset_solver CONFIG crosscheck/offset_params.json NAME offset_solver
                          NAMESPACE flightsim::gen_offset)
flightsim_generate_solver(crosscheck_offset_solver_float CONFIG crosscheck/offset_params.json
                          NAME offset_solver_float NAMESPACE flightsim::gen_offset_float SCALAR float)
flightsim_add_catch_test(crosscheck_test
  SOURCES crosscheck/kinematics_test.cpp crosscheck/dynamics_test.cpp crosscheck/trajectory_test.cpp
          crosscheck/forward_kinematics_test.cpp crosscheck/custom_solver_test.cpp
  LIBRARIES flightsim_runtime crosscheck_offset_solver crosscheck_offset_solver_float)
target_compile_definitions(crosscheck_test PRIVATE
  FLIGHTSIM_CROSSCHECK_OFFSET_PARAMS="${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/offset_params.json")
# Benchmark peers vs the reference. The peer targets are created later (benchmarks/peers, and only when
# their CAS is installed), so the TARGET checks run at the end of the top-level directory.
function(flightsim_add_peers_test)
  set(peer_targets "")
  if(TARGET flightsim_peer_sympy)
    list(APPEND peer_targets flightsim_peer_sympy)
  endif()
  if(TARGET flightsim_peer_ginac)
    list(APPEND peer_targets flightsim_peer_ginac)
  endif()
  if(peer_targets)
    flightsim_add_catch_test(peers_test SOURCES ${PROJECT_SOURCE_DIR}/tests/peers/peers_test.cpp
                             LIBRARIES flightsim_runtime ${peer_targets})
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL flightsim_add_peers_test)
# @simulation-tests
flightsim_add_catch_test(simulation_test
  SOURCES simulation/scenario_test.cpp simulation/cubic_spline_test.cpp simulation/trajectory_file_test.cpp
          simulation/sampling_test.cpp simulation/report_test.cpp simulation/simulate_test.cpp
  LIBRARIES flightsim_runtime fmt::fmt)
# @cli-tests
add_subdirectory(cli)
# @firmware-tests
add_subdirectory(firmware)
# @fuzz
option(FLIGHTSIM_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; .ci/fuzz.sh)" OFF)
add_subdirectory(fuzz)
