# Packaging - builds a separate consumer project out of tree, as a user would, and checks it:
#   configure + build; run its program (host) and compare leg lengths and inverse dynamics with the
#   flightsim CLI for the same parameter file; then edit the parameter file, rebuild, and check that the
#   solver header was regenerated and the numbers changed to the CLI's new ones. For the Cortex-M4F
#   consumer (no program to run) the rebuilt library must change and need no double or heap support.
#
# cmake -DMODE=subdirectory|package|firmware -DCONSUMER=dir -DMAIN=consumer_main.cpp -DPARAMS=file.json
#       -DWORK_DIR=dir -DCLI=flightsim -DGENERATOR=<cmake generator> -DBUILD_TYPE=Release
#       -DCOMPARE=relative_difference [-DCXX=compiler] [-DLAUNCHER=ccache] [-DSOURCE_DIR=repository]
#       [-DPREFIX=installed prefix]
#       [-DTOOLCHAIN=file -DNM=arm-none-eabi-nm] -P consumer_case.cmake
cmake_minimum_required(VERSION 3.25)

set(state_pose "0.02,-0.01,0.03,0.05,-0.04,0.1")  # the state of consumer_main.cpp
set(state_q "${state_pose},0.3,0.2,-0.5")
set(state_qd "0.1,-0.05,0.02,0.1,0.05,-0.1,1.0,-0.5,2.0")
set(state_qdd "-0.2,0.1,0.3,0.2,-0.1,0.05,0.5,1.0,-1.5")

include(${CMAKE_CURRENT_LIST_DIR}/run_checked.cmake)

# --- a fresh copy of the consumer project with its own parameter file
set(src ${WORK_DIR}/src)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(COPY ${CONSUMER}/ DESTINATION ${src})
if(NOT MODE STREQUAL "firmware")
  file(COPY_FILE ${MAIN} ${src}/main.cpp)
endif()
file(COPY_FILE ${PARAMS} ${src}/my_rig.json)

set(configure_args -S ${src} -B ${build} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
if(DEFINED CXX AND NOT MODE STREQUAL "firmware")
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX})
endif()
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(MODE STREQUAL "subdirectory")
  list(APPEND configure_args -DFLIGHTSIM_SOURCE_DIR=${SOURCE_DIR})
else()
  list(APPEND configure_args -DCMAKE_PREFIX_PATH=${PREFIX})
endif()
if(MODE STREQUAL "firmware")
  list(APPEND configure_args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
endif()
run(${CMAKE_COMMAND} ${configure_args})
# Generator only: no test or benchmark package looked for (find_package leaves <name>_DIR in the cache).
if(MODE STREQUAL "subdirectory")
  file(STRINGS ${build}/CMakeCache.txt looked_for REGEX "^(Catch2|benchmark)_DIR")
  if(looked_for)
    message(FATAL_ERROR "consumer_case: the generator-only configure looked for ${looked_for}")
  endif()
endif()

set(header ${build}/my_rig_solver_generated/my_rig_solver.hpp)

# Parses the program's "L: ..", "F: ..", "M: .." lines into L, F, M (lists) in the caller.
function(run_program)
  run(${build}/my_rig)
  foreach(name L F M)
    if(NOT run_output MATCHES "${name}:([^\n]*)")
      message(FATAL_ERROR "consumer_case: no '${name}:' line in the program's output:\n${run_output}")
    endif()
    string(STRIP "${CMAKE_MATCH_1}" values)
    string(REPLACE " " ";" values "${values}")
    set(${name} "${values}" PARENT_SCOPE)
  endforeach()
endfunction()

# The CLI's double answer for the same file and state: ${name}_ref lists in the caller.
function(run_cli config)
  run(${CLI} ik --config ${config} --pose ${state_pose})
  string(JSON count LENGTH "${run_output}" L)
  set(L_ref "")
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON v GET "${run_output}" L ${i})
    list(APPEND L_ref ${v})
  endforeach()
  run(${CLI} id --config ${config} --q ${state_q} --qd ${state_qd} --qdd ${state_qdd})
  foreach(name F M)
    set(${name}_ref "")
    string(JSON count LENGTH "${run_output}" ${name})
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON v GET "${run_output}" ${name} ${i})
      list(APPEND ${name}_ref ${v})
    endforeach()
    set(${name}_ref "${${name}_ref}" PARENT_SCOPE)
  endforeach()
  set(L_ref "${L_ref}" PARENT_SCOPE)
endfunction()

# Largest |a - b| over the largest |b| (relative_difference.cpp); fails unless it is in [low, high].
function(expect_relative_difference what a b low high)
  list(JOIN a "," a_text)
  list(JOIN b "," b_text)
  execute_process(COMMAND ${COMPARE} ${a_text} ${b_text} RESULT_VARIABLE status OUTPUT_VARIABLE difference
                  ERROR_VARIABLE difference OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer_case (${MODE}): ${what}: ${difference}")
  endif()
  # CMake compares numbers as doubles (if(... LESS ...) accepts 1.5e-07).
  if(difference LESS low OR difference GREATER high)
    message(FATAL_ERROR "consumer_case (${MODE}): ${what}: relative difference ${difference}, expected "
                        "${low} to ${high}\n  got      ${a_text}\n  expected ${b_text}")
  endif()
  message(STATUS "${what}: relative difference ${difference}")
endfunction()

# Float against double: the float solvers are tested to 1e-5 (lengths) and 1e-4 (efforts) relative to
# the largest magnitude (tests/crosscheck, tests/firmware/robustness_test.cpp); the same bounds here.
function(expect_cli_answer config when)
  run_program()
  run_cli(${config})
  expect_relative_difference("leg lengths ${when}" "${L}" "${L_ref}" 0 1e-5)
  expect_relative_difference("leg forces ${when}" "${F}" "${F_ref}" 0 1e-4)
  expect_relative_difference("ring torques ${when}" "${M}" "${M_ref}" 0 1e-4)
  foreach(name L F M)
    set(${name} "${${name}}" PARENT_SCOPE)
  endforeach()
endfunction()

# --- build and check with the file as given
run(${CMAKE_COMMAND} --build ${build})
if(NOT EXISTS ${header})
  message(FATAL_ERROR "consumer_case: ${header} was not generated")
endif()
file(SHA256 ${header} header_before)
if(MODE STREQUAL "firmware")
  file(GLOB library ${build}/*motion_controller.a)
  if(NOT library)
    message(FATAL_ERROR "consumer_case: the firmware build made no libmotion_controller.a in ${build}")
  endif()
  file(SHA256 ${library} library_before)
else()
  expect_cli_answer(${src}/my_rig.json "as given")
  set(L_before "${L}")
  set(F_before "${F}")
endif()

# Generator only: the CLI and the runtime were not built.
if(MODE STREQUAL "subdirectory" AND EXISTS ${build}/flightsim/bin/flightsim)
  message(FATAL_ERROR "consumer_case: FLIGHTSIM_GENERATOR_ONLY built the flightsim CLI")
endif()

# --- the user edits the parameter file: a higher platform (h) and a heavier one (platform mass)
file(READ ${src}/my_rig.json json)
set(mass_new 95)
string(JSON json SET "${json}" geometry h "1.05")
string(JSON json SET "${json}" platform mass "${mass_new}")
file(WRITE ${src}/my_rig.json "${json}")
run(${CMAKE_COMMAND} --build ${build})
file(SHA256 ${header} header_after)
if(header_after STREQUAL header_before)
  message(FATAL_ERROR "consumer_case (${MODE}): ${header} was not regenerated after the parameter file changed")
endif()
if(MODE STREQUAL "firmware")
  file(SHA256 ${library} library_after)
  if(library_after STREQUAL library_before)
    message(FATAL_ERROR "consumer_case (firmware): the library was not rebuilt after the parameter file changed")
  endif()
  # What a Cortex-M4F must not need (the firmware check's list, in short): software double, heap, unwinding.
  run(${NM} -u ${library})
  string(REGEX MATCHALL "(__aeabi_d[a-z0-9]*|__aeabi_f2d|malloc|free|_Zn[wa][jm]|__cxa_[a-z_]*|_Unwind_[A-Za-z_]*)"
         forbidden "${run_output}")
  if(forbidden)
    list(REMOVE_DUPLICATES forbidden)
    message(FATAL_ERROR "consumer_case (firmware): the library needs ${forbidden}")
  endif()
  message(STATUS "firmware consumer rebuilt for h = 1.05 m, platform mass ${mass_new} kg; undefined symbols:\n${run_output}")
else()
  expect_cli_answer(${src}/my_rig.json "after the edit (h -> 1.05 m, platform mass -> ${mass_new} kg)")
  # The edit moves every leg by several cm and adds weight to every leg: far above float noise.
  expect_relative_difference("leg lengths changed by the edit" "${L}" "${L_before}" 1e-3 1)
  expect_relative_difference("leg forces changed by the edit" "${F}" "${F_before}" 1e-3 1)
endif()
