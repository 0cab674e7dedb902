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
