# Firmware readiness: the Cortex-M4F cross-build check of the float solver (only where the Arm GNU
# toolchain is installed), its instructions per call on QEMU's Cortex-M4F board (where qemu-system-arm
# and python3 are installed too) and the host-side float robustness test.

flightsim_add_catch_test(robustness_test
  SOURCES robustness_test.cpp
  LIBRARIES flightsim_generated)

find_program(FLIGHTSIM_ARM_CXX arm-none-eabi-g++)
find_program(FLIGHTSIM_ARM_NM arm-none-eabi-nm)
find_program(FLIGHTSIM_ARM_SIZE arm-none-eabi-size)
if(NOT (FLIGHTSIM_ARM_CXX AND FLIGHTSIM_ARM_NM AND FLIGHTSIM_ARM_SIZE))
  message(STATUS "arm-none-eabi toolchain not found: the Cortex-M4F firmware check is not registered")
  return()
endif()

# The target's flags (the brief's Cortex-M4F profile). EIGEN_NO_MALLOC turns any Eigen heap
# allocation into an assertion, so an accidental dynamic-size expression shows up as an external
# __assert_func/malloc reference; EIGEN_DONT_VECTORIZE because Eigen has no vector path for the M4F.
set(firmware_flags
  -std=c++14 -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -Os
  -fno-exceptions -fno-rtti -fstack-usage -ffunction-sections
  -DEIGEN_NO_MALLOC -DEIGEN_DONT_VECTORIZE -Wall -Wextra)
list(JOIN firmware_flags "|" firmware_flags_arg)

# The default machine as firmware generates it, with the default statement order (--schedule latency).
# Depth first (--schedule size) measured larger on the M4F for every solver checked here (2026-12-24,
# after the Newton-Euler terms moved to body coordinates): 29,324 against 28,654 bytes for this one,
# 22,028 / 21,306 (hexapod), 34,824 / 34,354 (one ring), 75,044 / 67,086 (workspace limits), and
# forward_kinematics 11,087 against 10,862 instructions. Copied to flightsim/default_solver.hpp, the
# path the firmware sources include.
flightsim_generate_solver(firmware_default_solver CONFIG ${PROJECT_SOURCE_DIR}/params/default_params.json
                          NAME default_solver NAMESPACE flightsim::gen_default)
set(firmware_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware_default_solver_include)
add_custom_command(
  OUTPUT ${firmware_generated_dir}/flightsim/default_solver.hpp
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          ${CMAKE_CURRENT_BINARY_DIR}/firmware_default_solver_generated/default_solver.hpp
          ${firmware_generated_dir}/flightsim/default_solver.hpp
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/firmware_default_solver_generated/default_solver.hpp
  COMMENT "Copying the Cortex-M4F default solver to flightsim/default_solver.hpp"
  VERBATIM)
add_custom_target(firmware_default_solver_include DEPENDS ${firmware_generated_dir}/flightsim/default_solver.hpp)
get_target_property(firmware_eigen_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(JOIN firmware_eigen_dirs "|" firmware_eigen_arg)

# The instruction-count probe on the host: its results are what the emulated M4 must reproduce.
find_program(FLIGHTSIM_QEMU_ARM qemu-system-arm)
# Debian's interpreter first (the counter needs only the standard library; a shim earlier on PATH may not work).
find_program(FLIGHTSIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FLIGHTSIM_PYTHON3 NAMES python3)
set(firmware_count_args "")
if(FLIGHTSIM_QEMU_ARM AND FLIGHTSIM_PYTHON3)
  add_executable(m4_probe_host m4_probe.cpp m4_probe_host.cpp cortex_m4f.cpp)
  target_include_directories(m4_probe_host PRIVATE ${firmware_generated_dir})
  target_link_libraries(m4_probe_host PRIVATE Eigen3::Eigen)
  add_dependencies(m4_probe_host firmware_default_solver_include)
  target_compile_features(m4_probe_host PRIVATE cxx_std_14)
  flightsim_set_warnings(m4_probe_host)
  set(firmware_count_args -DQEMU=${FLIGHTSIM_QEMU_ARM} -DPYTHON=${FLIGHTSIM_PYTHON3}
                          -DHOST_PROBE=$<TARGET_FILE:m4_probe_host>)
else()
  message(STATUS "qemu-system-arm or python3 not found: the firmware table gets no instruction counts "
                 "(apt-get install qemu-system-arm)")
endif()

# The default machine generated with --trig std: its instruction counts are the table's column without
# the inline sin_cos kernel.
flightsim_generate_solver(firmware_std_trig_solver CONFIG ${PROJECT_SOURCE_DIR}/params/default_params.json
                          NAME default_solver NAMESPACE flightsim::gen_default TRIG std)
if(FLIGHTSIM_QEMU_ARM AND FLIGHTSIM_PYTHON3)
  list(APPEND firmware_count_args
       -DCOMPARE_HEADER=${CMAKE_CURRENT_BINARY_DIR}/firmware_std_trig_solver_generated/default_solver.hpp)
endif()

set(firmware_common_args
  -DCXX=${FLIGHTSIM_ARM_CXX} -DNM=${FLIGHTSIM_ARM_NM} -DSIZE=${FLIGHTSIM_ARM_SIZE}
  -DFLAGS=${firmware_flags_arg} -DSYSTEM_INCLUDES=${firmware_eigen_arg})

add_test(NAME firmware.cortex_m4f_float_solver
  COMMAND ${CMAKE_COMMAND} ${firmware_common_args}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/cortex_m4f.cpp
          -DINCLUDES=${firmware_generated_dir}
          -DHEADER=${firmware_generated_dir}/flightsim/default_solver.hpp -DNAMESPACE=gen_default
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cortex_m4f
          -DTABLE=${CMAKE_BINARY_DIR}/firmware-table.md
          -DCOMMITTED_TABLE=${CMAKE_CURRENT_SOURCE_DIR}/README-table.md
          -DFLASH_BUDGET=36864 -DSTACK_BUDGET=1024 -DLINK_LIBRARIES=m|c|gcc ${firmware_count_args}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cortex_m4f.cmake)

# Solvers users generate for their own machines: a plain 6-DOF hexapod and a one-ring machine, each
# generated at build time from its parameter file and cross-built with the same flags and checks.
set(firmware_user_machines hexapod:hexapod_6_3 one_ring:one_ring)
set(firmware_user_targets "")
foreach(entry IN LISTS firmware_user_machines)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 machine)
  list(GET entry 1 config)
  flightsim_generate_solver(firmware_${machine}_solver CONFIG ${PROJECT_SOURCE_DIR}/tests/crosscheck/mechanisms/${config}.json
                            NAME ${machine}_solver NAMESPACE flightsim::gen_${machine})
  list(APPEND firmware_user_targets firmware_${machine}_solver_generate)
  set(user_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware_${machine}_solver_generated)
  add_test(NAME firmware.cortex_m4f_user_${machine}_solver
    COMMAND ${CMAKE_COMMAND} ${firmware_common_args}
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/user_${machine}_m4f.cpp
            -DINCLUDES=${user_dir} -DHEADER=${user_dir}/${machine}_solver.hpp -DNAMESPACE=gen_${machine}
            -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/user_${machine}
            -DTABLE=${CMAKE_BINARY_DIR}/firmware-table-${machine}.md
            -DFLASH_BUDGET=36864 -DSTACK_BUDGET=1024 -DLINK_LIBRARIES=m|c|gcc
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cortex_m4f.cmake)
  set_tests_properties(firmware.cortex_m4f_user_${machine}_solver PROPERTIES LABELS firmware TIMEOUT 300)
endforeach()
# The full workspace_margin (every limit stated): a kinematics-only solver of the default machine; its
# Jacobi sweeps alone are about 15 KiB, hence the larger flash budget.
flightsim_generate_solver(firmware_workspace_limits_solver CONFIG ${PROJECT_SOURCE_DIR}/tests/crosscheck/workspace_limits.json
                          NAME workspace_limits_solver NAMESPACE flightsim::gen_workspace_limits)
list(APPEND firmware_user_targets firmware_workspace_limits_solver_generate)
set(user_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware_workspace_limits_solver_generated)
add_test(NAME firmware.cortex_m4f_user_workspace_limits_solver
  COMMAND ${CMAKE_COMMAND} ${firmware_common_args}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/user_workspace_limits_m4f.cpp
          -DINCLUDES=${user_dir} -DHEADER=${user_dir}/workspace_limits_solver.hpp -DNAMESPACE=gen_workspace_limits
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/user_workspace_limits
          -DTABLE=${CMAKE_BINARY_DIR}/firmware-table-workspace_limits.md
          -DFLASH_BUDGET=98304 -DSTACK_BUDGET=4096 -DLINK_LIBRARIES=m|c|gcc
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cortex_m4f.cmake)
set_tests_properties(firmware.cortex_m4f_user_workspace_limits_solver PROPERTIES LABELS firmware TIMEOUT 300)
# The headers must exist when ctest runs the checks.
add_custom_target(firmware_user_solvers ALL DEPENDS ${firmware_user_targets} firmware_std_trig_solver_generate
                                                   firmware_default_solver_include)

# The checker's self-test: the canary's planted defects must each be reported.
add_test(NAME firmware.check_reports_double_and_heap_use
  COMMAND ${CMAKE_COMMAND} ${firmware_common_args}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/firmware_canary.cpp
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/canary
          "-DEXPECT_PROBLEMS=software double helper: __aeabi_dmul|software double helper: __aeabi_f2d|heap allocation (malloc/free/operator new/delete): _Znaj|double arithmetic in float code:"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cortex_m4f.cmake)
set_tests_properties(firmware.cortex_m4f_float_solver firmware.check_reports_double_and_heap_use
  PROPERTIES LABELS firmware TIMEOUT 300)
