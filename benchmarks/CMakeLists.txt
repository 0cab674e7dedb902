# Benchmarks: the generated solvers against the hand-written reference and the peers (hand-written
# fixed-size Eigen, SymPy, GiNaC).
# Every benchmark executable exists once per configuration (FLIGHTSIM_BENCHMARK_CONFIGS):
#   native   -O3 -march=native  (what a user tuning for this machine gets)
#   portable -O2                (a distribution build: baseline x86-64, SSE2 only)
# The reference is recompiled into each configuration with the same flags, so that every variant of a
# comparison is built alike. run_benchmarks.py builds, runs and reports; ctest only runs a smoke pass.

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/peers/CMakeLists.txt)
  add_subdirectory(peers)
endif()

set(FLIGHTSIM_BENCHMARK_CONFIGS "native;portable" CACHE STRING
    "Benchmark configurations to build (native: -O3 -march=native, portable: -O2)")
# -g does not change GCC's code; it lets perf and callgrind_annotate map costs to source lines.
set(flightsim_bench_flags_native -O3 -march=native -g)
set(flightsim_bench_flags_portable -O2 -g)

set(flightsim_bench_reference_sources
  ${PROJECT_SOURCE_DIR}/runtime/reference/fk_algorithms.cpp
  ${PROJECT_SOURCE_DIR}/runtime/reference/mechanism.cpp
  ${PROJECT_SOURCE_DIR}/runtime/reference/reference_assembly_mode.cpp
  ${PROJECT_SOURCE_DIR}/runtime/reference/reference_body_motion.cpp
  ${PROJECT_SOURCE_DIR}/runtime/reference/reference_dynamics.cpp
  ${PROJECT_SOURCE_DIR}/runtime/reference/reference_forward_kinematics.cpp
  ${PROJECT_SOURCE_DIR}/runtime/reference/reference_kinematics.cpp
)
set(flightsim_bench_kernel_sources
  bench_pool.cpp
  kernel_table.cpp
  kernels_kinematics_generated.cpp
  kernels_kinematics_reference.cpp
  kernels_kinematics_peers.cpp
  kernels_dynamics_generated.cpp
  kernels_dynamics_reference.cpp
  kernels_dynamics_peers.cpp
  kernels_std_trig.cpp
)
set(flightsim_bench_peers "")
foreach(peer flightsim_peer_hand flightsim_peer_sympy flightsim_peer_ginac)
  if(TARGET ${peer})
    list(APPEND flightsim_bench_peers ${peer})
  endif()
endforeach()

# The configuration's flags on one target; NDEBUG always (Eigen's asserts are not part of any variant).
function(flightsim_bench_configure target cfg)
  if(NOT DEFINED flightsim_bench_flags_${cfg})
    message(FATAL_ERROR "FLIGHTSIM_BENCHMARK_CONFIGS: unknown configuration '${cfg}' (native or portable)")
  endif()
  string(REPLACE ";" " " flags_text "${flightsim_bench_flags_${cfg}}")
  target_compile_options(${target} PRIVATE ${flightsim_bench_flags_${cfg}})
  target_compile_definitions(${target} PRIVATE NDEBUG FLIGHTSIM_BENCH_FLAGS="${flags_text}")
  target_compile_features(${target} PRIVATE cxx_std_20)
  flightsim_set_warnings(${target})
  if(cfg STREQUAL "native")
    # -march=native code depends on the CPU: on AVX-512 machines GCC 12 warns inside its own
    # intrinsics as Eigen inlines them, about no line of ours: _mm256_undefined_pd() is uninitialized
    # by design (-Wmaybe-uninitialized; GCC bug 105593, fixed in GCC 13), and Eigen's 8-double packet
    # path, which a 6-vector never takes at run time, is flagged on such a vector (-Warray-bounds).
    # Silenced for this configuration and these compilers only; never an error elsewhere either.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-array-bounds)
    endif()
    target_compile_options(${target} PRIVATE -Wno-error)
  endif()
endfunction()

flightsim_generate_solver(flightsim_bench_general_6_6_solver
  CONFIG ${PROJECT_SOURCE_DIR}/tests/crosscheck/mechanisms/general_6_6.json
  NAME general_6_6_solver NAMESPACE flightsim::gen_general_6_6)
# The default machine with std::sin / std::cos, to measure the inline sin_cos kernel against.
flightsim_generate_solver(flightsim_bench_std_trig_solver
  CONFIG ${PROJECT_SOURCE_DIR}/params/default_params.json
  NAME default_solver_std_trig NAMESPACE flightsim::gen_default_std_trig TRIG std)
flightsim_generate_solver(flightsim_bench_workspace_limits_solver
  CONFIG ${PROJECT_SOURCE_DIR}/tests/crosscheck/workspace_limits.json
  NAME workspace_limits_solver NAMESPACE flightsim::gen_workspace_limits)
foreach(cfg IN LISTS FLIGHTSIM_BENCHMARK_CONFIGS)
  add_library(flightsim_bench_reference_${cfg} STATIC ${flightsim_bench_reference_sources})
  target_link_libraries(flightsim_bench_reference_${cfg} PUBLIC flightsim_params Eigen3::Eigen)
  flightsim_bench_configure(flightsim_bench_reference_${cfg} ${cfg})

  add_library(flightsim_bench_kernels_${cfg} STATIC ${flightsim_bench_kernel_sources})
  target_link_libraries(flightsim_bench_kernels_${cfg}
    PUBLIC flightsim_bench_reference_${cfg}
    PRIVATE flightsim_generated flightsim_bench_std_trig_solver ${flightsim_bench_peers})
  flightsim_bench_configure(flightsim_bench_kernels_${cfg} ${cfg})

  foreach(area kinematics dynamics)
    add_executable(${area}_benchmark_${cfg} ${area}_benchmark.cpp benchmark_main.cpp)
    target_link_libraries(${area}_benchmark_${cfg} PRIVATE flightsim_bench_kernels_${cfg} benchmark::benchmark)
    flightsim_bench_configure(${area}_benchmark_${cfg} ${cfg})
  endforeach()

  # What generality costs: default machine vs a general 6-6 baked solver vs the runtime-parameter solver.
  add_executable(general_mechanism_benchmark_${cfg} general_mechanism_benchmark.cpp)
  target_link_libraries(general_mechanism_benchmark_${cfg}
    PRIVATE flightsim_bench_general_6_6_solver flightsim_generated flightsim_params benchmark::benchmark)
  target_include_directories(general_mechanism_benchmark_${cfg} PRIVATE ${PROJECT_SOURCE_DIR})
  flightsim_bench_configure(general_mechanism_benchmark_${cfg} ${cfg})

  # Batch evaluation: scalar calls vs packets on one and two threads (runtime/batch/).
  add_executable(batch_benchmark_${cfg} batch_benchmark.cpp)
  target_link_libraries(batch_benchmark_${cfg} PRIVATE flightsim_generated benchmark::benchmark)
  target_include_directories(batch_benchmark_${cfg} PRIVATE ${PROJECT_SOURCE_DIR})
  flightsim_bench_configure(batch_benchmark_${cfg} ${cfg})
  if(cfg STREQUAL "native")
    # GCC 12 warns inside its own AVX-512 sqrt intrinsic (_mm512_undefined_pd seen as uninitialised,
    # GCC bug 105593, fixed in GCC 13) wherever runtime/batch/packet.h's sqrt is inlined.
    target_compile_options(batch_benchmark_${cfg} PRIVATE -Wno-uninitialized)
  endif()

  # The per-cycle workspace check beside the leg lengths.
  add_executable(workspace_margin_benchmark_${cfg} workspace_margin_benchmark.cpp)
  target_link_libraries(workspace_margin_benchmark_${cfg}
    PRIVATE flightsim_bench_workspace_limits_solver flightsim_generated flightsim_params benchmark::benchmark)
  target_include_directories(workspace_margin_benchmark_${cfg} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(workspace_margin_benchmark_${cfg} PRIVATE
    FLIGHTSIM_WORKSPACE_LIMITS_PARAMS="${PROJECT_SOURCE_DIR}/tests/crosscheck/workspace_limits.json")
  flightsim_bench_configure(workspace_margin_benchmark_${cfg} ${cfg})

  add_executable(benchmark_driver_${cfg} benchmark_driver.cpp)
  target_link_libraries(benchmark_driver_${cfg} PRIVATE flightsim_bench_kernels_${cfg})
  flightsim_bench_configure(benchmark_driver_${cfg} ${cfg})

  add_custom_target(benchmarks_${cfg} DEPENDS kinematics_benchmark_${cfg} dynamics_benchmark_${cfg}
                                              benchmark_driver_${cfg} general_mechanism_benchmark_${cfg}
                                              batch_benchmark_${cfg} workspace_margin_benchmark_${cfg})
endforeach()

# Smoke runs only: every binary starts, runs each benchmark briefly and exits 0 (timings never asserted);
# the driver's --check proves every variant computes the function it is named after.
if(FLIGHTSIM_BUILD_TESTS)
  foreach(cfg IN LISTS FLIGHTSIM_BENCHMARK_CONFIGS)
    foreach(area kinematics dynamics)
      add_test(NAME benchmark.${area}_${cfg}.smoke
               COMMAND ${area}_benchmark_${cfg} --benchmark_min_time=0.001)
    endforeach()
    add_test(NAME benchmark.batch_${cfg}.smoke COMMAND batch_benchmark_${cfg} --benchmark_min_time=0.001)
    add_test(NAME benchmark.general_mechanism_${cfg}.smoke
             COMMAND general_mechanism_benchmark_${cfg} --benchmark_min_time=0.001)
    add_test(NAME benchmark.workspace_margin_${cfg}.smoke
             COMMAND workspace_margin_benchmark_${cfg} --benchmark_min_time=0.001)
    add_test(NAME benchmark.driver_${cfg}.variants_agree_with_reference
             COMMAND benchmark_driver_${cfg} --check)
    add_test(NAME benchmark.driver_${cfg}.measured_calls
             COMMAND benchmark_driver_${cfg} --kernel leg_lengths/generated --calls 10)
  endforeach()
  # The script that makes RESULTS.md's batch table reads the rows it names from the native binary.
  find_program(FLIGHTSIM_BENCH_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(FLIGHTSIM_BENCH_PYTHON3 AND "native" IN_LIST FLIGHTSIM_BENCHMARK_CONFIGS)
    add_test(NAME benchmark.batch_table.smoke
             COMMAND ${FLIGHTSIM_BENCH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/batch_table.py
                     $<TARGET_FILE:batch_benchmark_native> --runs 1 --repetitions 2 --min-time 0.001)
  endif()
endif()

# The workspace scans' bulk evaluation, poses per second: generated kernels against Limits (built with
# the runtime's own flags, as the CLI is; run by hand for RESULTS.md "Workspace scans", smoke-tested by ctest).
add_executable(workspace_scan_benchmark workspace_scan_benchmark.cpp)
target_link_libraries(workspace_scan_benchmark PRIVATE flightsim_runtime benchmark::benchmark)
target_compile_definitions(workspace_scan_benchmark PRIVATE
  FLIGHTSIM_WORKSPACE_LIMITS_PARAMS="${PROJECT_SOURCE_DIR}/tests/crosscheck/workspace_limits.json")
flightsim_set_warnings(workspace_scan_benchmark)
if(FLIGHTSIM_BUILD_TESTS)
  add_test(NAME benchmark.workspace_scan.smoke COMMAND workspace_scan_benchmark --benchmark_min_time=0.001)
endif()

# The CLI's engines per call on any parameter file (a chrono loop, run by hand: README "The generated
# engine for any file"); built with the runtime's own flags, as the CLI is.
add_executable(engine_per_call engine_per_call.cpp)
target_link_libraries(engine_per_call PRIVATE flightsim_runtime)
flightsim_set_warnings(engine_per_call)
