# CLI tests: in process (run_cli and the commands: every documented exit status, JSON and message), and a
# few end-to-end runs of bin/flightsim that prove the executable's wiring: the exit status reaches the
# process, results go to stdout, messages to stderr, files are written.

flightsim_add_catch_test(cli_vector_argument_test
  SOURCES vector_argument_test.cpp
  LIBRARIES flightsim_cli fmt::fmt)
# The whole CLI in process (run_cli), so that seeded random states and command lines run fast.
flightsim_add_catch_test(cli_app_test
  SOURCES app_test.cpp command_cases_test.cpp machines_test.cpp usage_hints_test.cpp
  LIBRARIES flightsim_cli fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(cli_app_test PRIVATE FLIGHTSIM_CLI_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
flightsim_add_catch_test(cli_workspace_test
  SOURCES workspace_cli_test.cpp
  LIBRARIES flightsim_cli nlohmann_json::nlohmann_json)
flightsim_add_catch_test(cli_leg_limit_check_test
  SOURCES leg_limit_check_test.cpp
  LIBRARIES flightsim_cli fmt::fmt)
flightsim_add_catch_test(cli_singularity_flags_test
  SOURCES singularity_flags_test.cpp
  LIBRARIES flightsim_cli nlohmann_json::nlohmann_json)
# simulate --dynamics forward through the built executable.
flightsim_add_catch_test(cli_forward_test
  SOURCES forward_cli_test.cpp
  LIBRARIES flightsim_runtime fmt::fmt)
target_compile_definitions(cli_forward_test PRIVATE FLIGHTSIM_CLI="$<TARGET_FILE:flightsim>")
add_dependencies(cli_forward_test flightsim)

# flightsim_add_cli_test(<name> EXIT <status> [ARGS <argument>...]
#   [STDOUT <regex>] [STDERR <regex>] [STDOUT_EMPTY] [SETUP <argument>...]
#   [REMOVE <path>] [FILE <path>] [FILE_REGEX <regex>] [TINY <key>:<k>...])
# Runs `flightsim ARGS...` through run_cli_case.cmake. SETUP runs `flightsim SETUP...` first and
# replaces "@KEY@" in ARGS by its JSON array KEY. TINY key:k requires every number of the output's
# "key" to be below 1e-k in magnitude (run_cli_case.cmake's EXPECT_TINY). Regexes are CMake regexes (no {n} counts); keep
# their brackets balanced, since CMake list handling treats an unbalanced '[' specially.
function(flightsim_add_cli_test name)
  cmake_parse_arguments(ARG "STDOUT_EMPTY" "EXIT;STDOUT;STDERR;REMOVE;FILE;FILE_REGEX"
    "ARGS;SETUP;TINY" ${ARGN})
  if(NOT DEFINED ARG_EXIT)
    message(FATAL_ERROR "flightsim_add_cli_test(${name}): EXIT is required")
  endif()
  set(command_line "$<TARGET_FILE:flightsim>")
  foreach(argument IN LISTS ARG_ARGS)
    string(APPEND command_line "|${argument}")
  endforeach()
  set(defines "-DCOMMAND=${command_line}" "-DEXPECT_EXIT=${ARG_EXIT}")
  if(DEFINED ARG_SETUP)
    list(JOIN ARG_SETUP "|" setup)
    list(APPEND defines "-DSETUP_COMMAND=$<TARGET_FILE:flightsim>|${setup}")
  endif()
  foreach(pair STDOUT:EXPECT_STDOUT_REGEX STDERR:EXPECT_STDERR_REGEX REMOVE:REMOVE_BEFORE
               FILE:EXPECT_FILE FILE_REGEX:EXPECT_FILE_REGEX)
    string(REPLACE ":" ";" pair "${pair}")
    list(GET pair 0 keyword)
    list(GET pair 1 variable)
    if(DEFINED ARG_${keyword})
      list(APPEND defines "-D${variable}=${ARG_${keyword}}")
    endif()
  endforeach()
  if(DEFINED ARG_TINY)
    list(JOIN ARG_TINY "|" tiny)
    list(APPEND defines "-DEXPECT_TINY=${tiny}")
  endif()
  if(ARG_STDOUT_EMPTY)
    list(APPEND defines "-DEXPECT_STDOUT_EMPTY=ON")
  endif()
  add_test(NAME "cli: ${name}"
    COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.cmake)
  set_tests_properties("cli: ${name}" PROPERTIES LABELS cli)
endfunction()

set(zeros6 0,0,0,0,0,0)
set(zeros9 0,0,0,0,0,0,0,0,0)
set(home_leg "1\\.1427306477614[0-9]*")
set(number "-?[0-9][0-9.e+-]*")

# --- the executable: one case per exit status and stream (command_cases_test.cpp has every case in process)
flightsim_add_cli_test("ik prints its JSON result on stdout and exits 0" EXIT 0
  ARGS ik --pose ${zeros6}
  STDOUT "^{\"L\":\\[${home_leg},${home_leg},${home_leg},${home_leg},${home_leg},${home_leg}\\]}\n$")
flightsim_add_cli_test("fk reads the legs ik printed and returns the home pose" EXIT 0
  SETUP ik --pose ${zeros6} --engine generated
  ARGS fk --legs @L@ --engine reference
  STDOUT "^{\"pose\":\\[${number}(,${number})*\\],\"iterations\":[0-3],\"residual\":${number}}\n$"
  TINY pose:11 residual:11)
flightsim_add_cli_test("help goes to stdout and exits 0" EXIT 0 ARGS --help
  STDOUT "ik.*fk.*id.*fd.*simulate.*view.*rad.*N·m.*Exit status")
flightsim_add_cli_test("a bad vector exits 2 with the message on stderr only" EXIT 2 STDOUT_EMPTY
  ARGS ik --pose 1,2,3 STDERR "--pose: expected 6 comma-separated numbers, got 3")
flightsim_add_cli_test("a file with workspace limits and hinge axes is accepted" EXIT 0
  ARGS ik --config ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/workspace_limits.json --pose ${zeros6} STDOUT "${home_leg}")
flightsim_add_cli_test("a joint-angle limit outside (0, pi) exits 2 naming the key" EXIT 2 STDOUT_EMPTY
  ARGS ik --config ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad_joint_angle.json --pose ${zeros6}
  STDERR "bad_joint_angle\\.json: limits\\.base_joint_angle: must lie strictly between 0 and")
flightsim_add_cli_test("a command-line parse error exits 2, not CLI11's own status" EXIT 2 STDOUT_EMPTY
  ARGS frobnicate STDERR "unknown command .frobnicate.")
flightsim_add_cli_test("a numerical failure exits 3 with the reason on stderr only" EXIT 3 STDOUT_EMPTY
  ARGS ik --pose 0,0,0.4,0,0,0 STDERR "ik: numerical failure: pose outside the leg limits")
flightsim_add_cli_test("a flagged result goes to stdout and its warning to stderr" EXIT 0
  ARGS fd --q 0,0,0,0,0,0,0,1.5707963267948966,0 --qd ${zeros9} --F 466.93,466.93,466.93,466.93,466.93,466.93 --M 0,0,0
  STDOUT "\"qdd\":.*\"warnings\":.\"near the gimbal singularity" STDERR "fd: warning: near the gimbal singularity")
set(sim_out ${CMAKE_CURRENT_BINARY_DIR}/simulate_out)
flightsim_add_cli_test("simulate rejects a bad option with exit 2" EXIT 2 STDOUT_EMPTY
  ARGS simulate --duration -5 --no-plots --out ${sim_out}/negative
  STDERR "--duration: must be a positive finite number of seconds, got -5")
if(FLIGHTSIM_VIEWER)
  flightsim_add_cli_test("simulate with figures writes the 3-D replay page" EXIT 0
    ARGS simulate --duration 0.1 --rate 50 --out ${sim_out}/view
    REMOVE ${sim_out}/view FILE ${sim_out}/view/view.html
    FILE_REGEX "\"format\":\"flightsim-view 1\",\"mode\":\"replay\"")
  set(view_out ${CMAKE_CURRENT_BINARY_DIR}/view_out)
  flightsim_add_cli_test("view writes the check page of a pose" EXIT 0 STDOUT_EMPTY
    ARGS view --pose 0,0,0.05,0,0,0.1745 --out ${view_out}/pose.html
    REMOVE ${view_out}/pose.html FILE ${view_out}/pose.html STDERR "wrote .*pose.html"
    FILE_REGEX "\"mode\":\"check\"")
  flightsim_add_cli_test("view draws a kinematics-only file, without forces" EXIT 0 STDOUT_EMPTY
    ARGS view --config ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/kinematics_only.json --out ${view_out}/kinematics.html
    REMOVE ${view_out}/kinematics.html FILE ${view_out}/kinematics.html FILE_REGEX "\"mode\":\"check\"")
  flightsim_add_cli_test("view of a pose outside the leg limits exits 3 and still writes the page" EXIT 3
    STDOUT_EMPTY ARGS view --pose 0,0,0.4,0,0,0 --out ${view_out}/outside.html
    REMOVE ${view_out}/outside.html FILE ${view_out}/outside.html STDERR "view: numerical failure: pose outside the leg limits")
endif()
flightsim_add_cli_test("view rejects a bad pose with exit 2" EXIT 2 STDOUT_EMPTY
  ARGS view --pose 1,2 STDERR "--pose: expected 6 comma-separated numbers, got 2")
flightsim_add_cli_test("view names an --out it cannot write with exit 2" EXIT 2 STDOUT_EMPTY
  ARGS view --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/view.html STDERR "--out: cannot create directory .*CMakeLists.txt")
flightsim_add_cli_test("simulate writes the trajectory CSV" EXIT 0
  ARGS simulate --duration 0.1 --rate 50 --no-plots --out ${sim_out}/short
  REMOVE ${sim_out}/short FILE ${sim_out}/short/trajectory.csv
  FILE_REGEX "^t,q1,q2,q3,q4,q5,q6,q7,q8,q9,qd1,[^\n]*,L1,[^\n]*,M1,M2,M3\n0(\\.0)?,")
