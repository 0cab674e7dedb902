# Tests: one Catch2 executable per area (see cmake/FlightsimHelpers.cmake), CLI tests via add_test.
add_library(flightsim_test_main OBJECT main.cpp)
target_link_libraries(flightsim_test_main PUBLIC Catch2::Catch2)
target_compile_features(flightsim_test_main PUBLIC cxx_std_20)

flightsim_add_catch_test(sym_test
  SOURCES sym/graph_test.cpp sym/differentiate_test.cpp sym/scaling_test.cpp sym/evaluate_test.cpp
          sym/substitute_test.cpp sym/simplify_test.cpp sym/linear_solve_test.cpp sym/rewrite_soundness_test.cpp
          sym/order_independence_test.cpp
  LIBRARIES flightsim_codegen Eigen3::Eigen)
flightsim_add_catch_test(codegen_test
  SOURCES codegen/schedule_test.cpp codegen/template_test.cpp codegen/emit_golden_test.cpp codegen/spec_errors_test.cpp
  LIBRARIES flightsim_codegen)
target_compile_definitions(codegen_test PRIVATE FLIGHTSIM_TEMPLATE_DIR="${PROJECT_SOURCE_DIR}/templates"
                                                FLIGHTSIM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/codegen/golden")
# Rewrites tests/codegen/golden/ from the current emitter (review the diff before committing).
add_custom_target(update-golden
  COMMAND ${CMAKE_COMMAND} -E env FLIGHTSIM_UPDATE_GOLDEN=1 $<TARGET_FILE:codegen_test> "[golden]"
  DEPENDS codegen_test
  COMMENT "Rewriting tests/codegen/golden/ from the emitter"
  VERBATIM)
# Emitted code vs the interpreter: codegen-test-functions emits a header of test functions at build time.
list(TRANSFORM FLIGHTSIM_TEMPLATE_NAMES PREPEND ${PROJECT_SOURCE_DIR}/templates/ OUTPUT_VARIABLE codegen_templates)
add_library(flightsim_codegen_test_functions STATIC codegen/test_functions.cpp)
target_include_directories(flightsim_codegen_test_functions PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flightsim_codegen_test_functions PUBLIC flightsim_codegen)
flightsim_set_warnings(flightsim_codegen_test_functions)
add_executable(codegen-test-functions codegen/test_functions_main.cpp)
target_link_libraries(codegen-test-functions PRIVATE flightsim_codegen_test_functions)
flightsim_set_warnings(codegen-test-functions)
set(codegen_test_header_dir ${CMAKE_CURRENT_BINARY_DIR}/codegen_test_functions)
add_custom_command(
  OUTPUT ${codegen_test_header_dir}/flightsim_test/test_functions.hpp
  COMMAND codegen-test-functions ${codegen_test_header_dir} ${PROJECT_SOURCE_DIR}/templates
  # write_if_changed keeps an unchanged file's time stamp; touch it so the rule is satisfied.
  COMMAND ${CMAKE_COMMAND} -E touch ${codegen_test_header_dir}/flightsim_test/test_functions.hpp
  DEPENDS codegen-test-functions ${codegen_templates}
  COMMENT "Emitting the codegen test functions"
  VERBATIM)
flightsim_add_catch_test(codegen_emitted_test
  SOURCES codegen/emitted_code_test.cpp codegen/golden_compile_test.cpp
          ${codegen_test_header_dir}/flightsim_test/test_functions.hpp
  LIBRARIES flightsim_codegen_test_functions Eigen3::Eigen)
target_include_directories(codegen_emitted_test PRIVATE ${codegen_test_header_dir})
# The flightsim-codegen command line: exit codes, --report rows, --check on altered copies, determinism.
function(flightsim_add_codegen_cli_test name exit_status)
  cmake_parse_arguments(ARG "" "STDOUT;STDERR;STDOUT_EXCLUDES" "ARGS" ${ARGN})
  set(command_line "$<TARGET_FILE:flightsim-codegen>")
  foreach(argument IN LISTS ARG_ARGS)
    string(APPEND command_line "|${argument}")
  endforeach()
  set(defines "-DCOMMAND=${command_line}" "-DEXPECT_EXIT=${exit_status}")
  if(DEFINED ARG_STDOUT)
    list(APPEND defines "-DEXPECT_STDOUT_REGEX=${ARG_STDOUT}")
  endif()
  if(DEFINED ARG_STDERR)
    list(APPEND defines "-DEXPECT_STDERR_REGEX=${ARG_STDERR}")
  endif()
  if(DEFINED ARG_STDOUT_EXCLUDES)
    list(APPEND defines "-DEXPECT_STDOUT_EXCLUDES=${ARG_STDOUT_EXCLUDES}")
  endif()
  add_test(NAME "codegen_cli: ${name}" COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/codegen/codegen_cli_case.cmake)
endfunction()
flightsim_add_codegen_cli_test("no action exits 2" 2 STDERR "nothing to do")
flightsim_add_codegen_cli_test("an unknown flag exits 2" 2 ARGS --report --frobnicate STDERR "frobnicate")
flightsim_add_codegen_cli_test("a missing template folder exits 2" 2 ARGS --report --templates ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder)
flightsim_add_codegen_cli_test("a folder without templates exits 2 naming the template" 2
  ARGS --report --templates ${CMAKE_CURRENT_SOURCE_DIR}/codegen/golden STDERR "header.h.tmpl")
flightsim_add_codegen_cli_test("--help exits 0 and lists the actions" 0 ARGS --help STDOUT "--out.*--check.*--report")
set(codegen_cli_dir ${CMAKE_CURRENT_BINARY_DIR}/codegen_cli)
# --namespace and --name become C++ and a file path: invalid ones must be rejected, not emitted.
set(codegen_cli_params ${CMAKE_CURRENT_SOURCE_DIR}/codegen/determinism_params.json)
flightsim_add_codegen_cli_test("a --namespace that is not a C++ name exits 2" 2
  ARGS --config ${codegen_cli_params} --namespace flightsim::1st --out ${codegen_cli_dir}/bad_namespace STDERR "namespace")
flightsim_add_codegen_cli_test("a --namespace with an empty part exits 2" 2
  ARGS --config ${codegen_cli_params} --namespace flightsim:: --out ${codegen_cli_dir}/empty_namespace STDERR "namespace")
flightsim_add_codegen_cli_test("a --name that leaves the output folder exits 2" 2
  ARGS --config ${codegen_cli_params} --name ../escaped --out ${codegen_cli_dir}/bad_name/out STDERR "name")
# --functions: a selection keeps the functions it calls; the workspace scan kernels only on request.
set(codegen_cli_limits ${PROJECT_SOURCE_DIR}/params/default_params.json)
flightsim_add_codegen_cli_test("--functions keeps the functions the selection calls" 0
  ARGS --config ${codegen_cli_limits} --functions forward_kinematics --report
  STDOUT "solve_6x6.*leg_lengths.*leg_jacobian.*forward_kinematics_step.*forward_kinematics "
  STDOUT_EXCLUDES "inverse_dynamics |workspace_margin|leg_rates")
flightsim_add_codegen_cli_test("the workspace scan kernels are emitted only when --functions names them" 0
  ARGS --config ${codegen_cli_limits} --report STDOUT "workspace_margin"
  STDOUT_EXCLUDES "stroke_margin|geometric_margin|inverse_condition")
flightsim_add_codegen_cli_test("--functions emits a named scan kernel" 0
  ARGS --config ${codegen_cli_limits} --parameterized --functions inverse_condition --report
  STDOUT "inverse_condition" STDOUT_EXCLUDES "leg_lengths|workspace_margin")
flightsim_add_codegen_cli_test("--functions naming an unknown function exits 2 listing the known ones" 2
  ARGS --config ${codegen_cli_limits} --functions leg_lengths,frobnicate --report
  STDERR "no function 'frobnicate'.*leg_jacobian")
# A selection emits its functions as the full solver does: baked, parameterized, float.
foreach(case
    "baked|leg_rates,inverse_dynamics,forward_kinematics_step|solve_6x6,leg_lengths,leg_jacobian,leg_rates,inverse_dynamics,forward_kinematics_step|forward_kinematics,mass_matrix,energy,workspace_margin|"
    "parameterized|forward_dynamics,energy|forward_dynamics,energy|inverse_dynamics,leg_lengths,mass_matrix|--parameterized"
    "float|workspace_margin,gimbal_determinant|workspace_margin,gimbal_determinant|leg_rates,stroke_margin|--scalar,float")
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 label)
  list(GET fields 1 selection)
  list(GET fields 2 expected)
  list(GET fields 3 absent)
  list(GET fields 4 extra)
  add_test(NAME "codegen_cli: --functions ${selection} (${label}) emits each function as the full solver does"
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:flightsim-codegen> -DWORK_DIR=${codegen_cli_dir}/selection_${label}
            -DCONFIG=${codegen_cli_limits} -DSELECTION=${selection} -DEXPECTED=${expected} -DABSENT=${absent}
            -DEXTRA_ARGS=${extra} -P ${CMAKE_CURRENT_SOURCE_DIR}/codegen/codegen_selection_case.cmake)
endforeach()
flightsim_add_codegen_cli_test("--functions without --config exits 2" 2
  ARGS --functions leg_lengths --report STDERR "needs --config")
flightsim_add_codegen_cli_test("an unknown --schedule exits 2 naming the choices" 2
  ARGS --config ${PROJECT_SOURCE_DIR}/params/default_params.json --schedule fast --report
  STDERR "--schedule: fast not in .latency,size.")
add_test(NAME "codegen_cli: --report prints one row per function with consistent counts"
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:flightsim-codegen> -DWORK_DIR=${codegen_cli_dir}/report
          -DMIN_ROWS=22 -P ${CMAKE_CURRENT_SOURCE_DIR}/codegen/codegen_report_case.cmake)
foreach(mode pristine modified missing extra pruned)
  add_test(NAME "codegen_cli: --check on a copy, case ${mode}"
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:flightsim-codegen> -DWORK_DIR=${codegen_cli_dir}/check_${mode}
            -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/codegen/codegen_check_case.cmake)
endforeach()
add_test(NAME "codegen_cli: two runs write identical bytes, equal to the committed generated/"
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:flightsim-codegen> -DWORK_DIR=${codegen_cli_dir}/determinism
          -DCOMMITTED=${PROJECT_SOURCE_DIR}/generated -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/codegen/determinism_params.json
          -P ${CMAKE_CURRENT_SOURCE_DIR}/codegen/codegen_determinism_case.cmake)
add_test(NAME generated.up_to_date COMMAND flightsim-codegen --check ${PROJECT_SOURCE_DIR}/generated)
# One strict C++14 translation unit per generated header, including only that header (Eigen-only,
# no exceptions, no RTTI); linked into generated_test, which runs their instantiations.
add_library(flightsim_generated_standalone OBJECT
  generated/standalone_default_solver.cpp generated/standalone_solver.cpp generated/standalone_linear_solve.cpp)
set_target_properties(flightsim_generated_standalone PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON
                                                                CXX_EXTENSIONS OFF)
target_compile_options(flightsim_generated_standalone PRIVATE
  -Wall -Wextra -Werror -fno-exceptions -fno-rtti -Wconversion -Wshadow)
target_link_libraries(flightsim_generated_standalone PRIVATE flightsim_generated)
if(FLIGHTSIM_REGENERATE)
  set(compiled_generated_dir ${PROJECT_BINARY_DIR}/generated)
else()
  set(compiled_generated_dir ${PROJECT_SOURCE_DIR}/generated)
endif()
flightsim_add_catch_test(generated_test
  SOURCES generated/compile_test.cpp generated/standalone_test.cpp generated/branch_free_test.cpp
          generated/linear_solve_accuracy_test.cpp generated/sin_cos_test.cpp
  LIBRARIES flightsim_generated flightsim_generated_standalone Eigen3::Eigen)
target_compile_definitions(generated_test PRIVATE FLIGHTSIM_GENERATED_DIR="${compiled_generated_dir}"
                                                  FLIGHTSIM_COMMITTED_GENERATED_DIR="${PROJECT_SOURCE_DIR}/generated")
flightsim_add_catch_test(params_test
  SOURCES params/params_test.cpp params/workspace_keys_test.cpp
  LIBRARIES flightsim_params nlohmann_json::nlohmann_json)
target_compile_definitions(params_test PRIVATE
  FLIGHTSIM_DEFAULT_PARAMS_FILE="${PROJECT_SOURCE_DIR}/params/default_params.json")
flightsim_add_catch_test(reference_test
  SOURCES reference/reference_test.cpp reference/reference_dynamics_test.cpp reference/errata_test.cpp
          reference/assembly_mode_test.cpp reference/general_mechanism_test.cpp reference/mechanism_test.cpp
  LIBRARIES flightsim_runtime)
# runtime/engine: the Solver facade and the singularity measures
flightsim_add_catch_test(engine_test
  SOURCES engine/solver_test.cpp engine/conditioning_test.cpp engine/machine_forward_kinematics_test.cpp
          engine/general_engine_test.cpp engine/solver_batch_test.cpp
  LIBRARIES flightsim_runtime)
# runtime/workspace: the limit margins, segment distances and single-DOF excursions
flightsim_add_catch_test(workspace_test
  SOURCES workspace/excursions_test.cpp workspace/limits_test.cpp workspace/segment_distance_test.cpp
  LIBRARIES flightsim_runtime)
# runtime/batch: packet scalars and the batch API on the committed default solver, bit for bit against the
# scalar calls (no multiply-add fusion in either path, whatever flags a build adds).
flightsim_generate_solver(batch_auto_trig_solver CONFIG ${PROJECT_SOURCE_DIR}/params/default_params.json
                          NAME default_solver_auto_trig NAMESPACE flightsim::gen_auto_trig TRIG auto)
flightsim_add_catch_test(batch_test
  SOURCES batch/packet_test.cpp batch/evaluate_batch_test.cpp batch/trig_auto_test.cpp batch/workers_test.cpp
  LIBRARIES flightsim_runtime flightsim_generated batch_auto_trig_solver)
target_compile_options(batch_test PRIVATE -ffp-contract=off)
# The same for the AVX-512 register paths (runtime/batch/lane_transpose.h), built where this machine can run
# them: the flags above do not target AVX-512, so batch_test takes the lane-by-lane copies.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx512f -mfma")
check_cxx_source_runs([[int main() { return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma") ? 0 : 1; }]] FLIGHTSIM_HOST_HAS_AVX512F)
unset(CMAKE_REQUIRED_FLAGS)
if(FLIGHTSIM_HOST_HAS_AVX512F)
  flightsim_add_catch_test(batch_avx512_test
    SOURCES batch/lane_transpose_test.cpp batch/evaluate_batch_test.cpp
    LIBRARIES flightsim_runtime flightsim_generated)
  # Eigen needs -mfma beside AVX-512. -Wno-uninitialized: GCC 12 warns inside its own AVX-512 sqrt intrinsic
  # (GCC bug 105593, as in benchmarks/CMakeLists.txt).
  target_compile_options(batch_avx512_test PRIVATE -mavx512f -mfma -ffp-contract=off -Wno-uninitialized)
else()
  message(STATUS "batch_avx512_test not built: this machine cannot run AVX-512F code")
endif()
# Generated vs reference vs physics; two solvers generated at build time from a committed parameter file.
flightsim_generate_solver(crosscheck_offset_solver CONFIG crosscheck/offset_params.json NAME offset_solver
                          NAMESPACE flightsim::gen_offset)
flightsim_generate_solver(crosscheck_offset_solver_float CONFIG crosscheck/offset_params.json
                          NAME offset_solver_float NAMESPACE flightsim::gen_offset_float SCALAR float)
# General mechanisms: one solver baked from each file of crosscheck/mechanisms/.
set(general_mechanisms general_6_6 hexapod_6_3 two_axis_cabin one_ring kinematics_only)
set(general_mechanism_solvers "")
foreach(mechanism IN LISTS general_mechanisms)
  flightsim_generate_solver(crosscheck_${mechanism}_solver CONFIG crosscheck/mechanisms/${mechanism}.json
                            NAME ${mechanism}_solver NAMESPACE flightsim::gen_${mechanism})
  list(APPEND general_mechanism_solvers crosscheck_${mechanism}_solver)
endforeach()
flightsim_add_catch_test(crosscheck_test
  SOURCES crosscheck/kinematics_test.cpp crosscheck/dynamics_test.cpp crosscheck/trajectory_test.cpp
          crosscheck/forward_kinematics_test.cpp crosscheck/custom_solver_test.cpp crosscheck/general_mechanism_test.cpp
          crosscheck/workspace_solves_test.cpp
  LIBRARIES flightsim_runtime crosscheck_offset_solver crosscheck_offset_solver_float ${general_mechanism_solvers})
target_compile_definitions(crosscheck_test PRIVATE
  FLIGHTSIM_CROSSCHECK_OFFSET_PARAMS="${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/offset_params.json"
  FLIGHTSIM_MECHANISMS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/mechanisms")
# The generated workspace_margin against runtime/workspace's limit checks, and the branch-free geometry
# it is built from; one solver baked at build time from a file that states every limit.
flightsim_generate_solver(workspace_limits_solver CONFIG crosscheck/workspace_limits.json
                          NAME workspace_limits_solver NAMESPACE flightsim::gen_workspace_limits)
flightsim_add_catch_test(workspace_margin_test
  SOURCES crosscheck/workspace_margin_test.cpp sym/geometry_branch_free_test.cpp
  LIBRARIES flightsim_runtime flightsim_sym workspace_limits_solver flightsim_workspace_scan_kernels)
target_compile_definitions(workspace_margin_test PRIVATE
  FLIGHTSIM_WORKSPACE_LIMITS_PARAMS="${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/workspace_limits.json")
# Benchmark peers vs the reference. The peer targets are created later (benchmarks/peers, and only when
# their CAS is installed), so the TARGET checks run at the end of the top-level directory.
function(flightsim_add_peers_test)
  set(peer_targets "")
  if(TARGET flightsim_peer_hand)
    list(APPEND peer_targets flightsim_peer_hand)
  endif()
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
# runtime/motion: scenarios, trajectory files, splines, sampling, the closed-loop integrator
flightsim_add_catch_test(motion_test
  SOURCES motion/scenario_test.cpp motion/cubic_spline_test.cpp motion/trajectory_file_test.cpp
          motion/sampling_test.cpp motion/forward_dynamics_test.cpp motion/closed_loop_test.cpp
  LIBRARIES flightsim_runtime fmt::fmt)
# runtime/output: the report, the CSV columns, the tracking section and the 3-D page's data
flightsim_add_catch_test(output_test
  SOURCES output/report_test.cpp output/tracking_output_test.cpp output/view_page_test.cpp
          output/view_geometry_test.cpp output/workspace_output_test.cpp
  LIBRARIES flightsim_runtime fmt::fmt nlohmann_json::nlohmann_json)
# viewer/: the page in headless Chromium (skipped without chromium unless FLIGHTSIM_REQUIRE_BROWSER=1)
if(FLIGHTSIM_VIEWER)
  add_test(NAME viewer.browser
    COMMAND ${FLIGHTSIM_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/browser_test.mjs --flightsim $<TARGET_FILE:flightsim>
            --node-modules ${FLIGHTSIM_VIEWER_NODE_MODULES} --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser
            --screenshot ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser-view.png)
  set_tests_properties(viewer.browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# runtime/workspace: the grid scans and the bulk pose evaluation on the generated kernels
flightsim_add_catch_test(workspace_scan_test
  SOURCES workspace/grid_test.cpp workspace/region_test.cpp workspace/pose_evaluation_test.cpp
          workspace/scan_kernels_test.cpp
  LIBRARIES flightsim_runtime)
target_compile_definitions(workspace_scan_test PRIVATE
  FLIGHTSIM_WORKSPACE_ALL_LIMITS="${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/workspace_limits.json")
# runtime/pipeline: run_simulate end to end
flightsim_add_catch_test(pipeline_test
  SOURCES pipeline/simulate_test.cpp
  LIBRARIES flightsim_runtime fmt::fmt)
add_subdirectory(cli)
add_subdirectory(examples)
add_subdirectory(import)
add_subdirectory(firmware)
add_subdirectory(format)
add_subdirectory(packaging)
option(FLIGHTSIM_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; .ci/fuzz.sh)" OFF)
add_subdirectory(fuzz)
