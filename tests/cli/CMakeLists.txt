# CLI tests: the vector-argument parser's Catch2 test, and end-to-end runs of bin/flightsim that check
# exit status (INTERFACE.md: 0 ok, 2 bad input, 3 numerical failure), the JSON on stdout and stderr.

flightsim_add_catch_test(cli_vector_argument_test
  SOURCES vector_argument_test.cpp
  LIBRARIES flightsim_cli fmt::fmt)
# The whole CLI in process (run_cli), so that seeded random states and command lines run fast.
flightsim_add_catch_test(cli_app_test
  SOURCES app_test.cpp
  LIBRARIES flightsim_cli fmt::fmt nlohmann_json::nlohmann_json)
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

set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
set(zeros6 0,0,0,0,0,0)
set(zeros9 0,0,0,0,0,0,0,0,0)

# Expected numbers. MODEL.md: home leg length 1.1427 m, static leg force 466.93 N; more digits from
# the closed form L = |(k(2n1+m1) - k(n2+2m2), (m1-n2)/2, h)| = 1.1427306477614632 m and
# F = (m0 + m_r) g0 L / (6 h) = 466.93164611958133 N. A leg length is a handful of roundings from
# the parameters (error ~1e-15 m), so 13 decimals must agree; a leg force goes through a 6x6 solve
# (error ~cond * eps * 467 N, well below 1e-10 N at home), so 9 decimals must agree.
set(home_leg "1\\.1427306477614[0-9]*")
set(home_force "466\\.931646119[0-9]*")
# Bounds for TINY (|x| < 1e-k). fk: the iteration stops at a leg residual of 1e-12 m and
# dq ~ J^-1 dL with |J^-1| = O(1) at home, so the pose is below 1e-11. fd of id's own forces: Q is
# exact to ~eps * |J^T F| ~ 1e-12 and M(q) has eigenvalues of order 1..250, so qdd is below 1e-10
# with a wide margin for conditioning. Static ring torques are sums of products with zero rates.
set(pose_digits 11)
set(qdd_digits 10)
set(torque_digits 10)
set(number "-?[0-9][0-9.e+-]*")
set(six_home_legs "\"L\":\\[${home_leg},${home_leg},${home_leg},${home_leg},${home_leg},${home_leg}\\]")
set(static_forces "\"F\":\\[${home_force},${home_force},${home_force},${home_force},${home_force},${home_force}\\]")

# --- happy paths, both engines
foreach(engine generated reference)
  flightsim_add_cli_test("ik of the home pose gives six home leg lengths (${engine})" EXIT 0
    ARGS ik --pose ${zeros6} --engine ${engine}
    STDOUT "^{${six_home_legs}}\n$")
  flightsim_add_cli_test("id at home at rest gives the static leg force and no torque (${engine})"
    EXIT 0 ARGS id --q ${zeros9} --qd ${zeros9} --qdd ${zeros9} --engine ${engine}
    STDOUT "^{${static_forces},\"M\":\\[${number},${number},${number}\\]}\n$"
    TINY M:${torque_digits})
endforeach()
foreach(engines "generated;reference" "reference;generated" "generated;generated")
  list(GET engines 0 first)
  list(GET engines 1 second)
  flightsim_add_cli_test("fk of ik's home legs returns the home pose in few steps (${first} to ${second})"
    EXIT 0 SETUP ik --pose ${zeros6} --engine ${first}
    ARGS fk --legs @L@ --engine ${second}
    STDOUT "^{\"pose\":\\[${number}(,${number})*\\],\"iterations\":[0-3],\"residual\":${number}}\n$"
    TINY pose:${pose_digits} residual:${pose_digits})
  flightsim_add_cli_test("fd of id's static forces gives zero accelerations (${first} to ${second})"
    EXIT 0 SETUP id --q ${zeros9} --qd ${zeros9} --qdd ${zeros9} --engine ${first}
    ARGS fd --q ${zeros9} --qd ${zeros9} --F @F@ --M @M@ --engine ${second}
    STDOUT "^{\"qdd\":\\[${number}(,${number})*\\]}\n$" TINY qdd:${qdd_digits})
endforeach()
flightsim_add_cli_test("ik accepts a config file and a negative first element" EXIT 0
  ARGS ik --config ${fixtures}/no_limits.json --pose -0.01,0,0,0,0,0
  STDOUT "^{\"L\":\\[1\\.1[0-9.e-]*(,1\\.1[0-9.e-]*)*\\]}\n$")
flightsim_add_cli_test("fk starts from --guess" EXIT 0
  SETUP ik --pose 0.01,0.02,0.03,0.04,0.05,0.06
  ARGS fk --legs @L@ --guess 0.01,0.02,0.03,0.04,0.05,0.06
  STDOUT "^{\"pose\":\\[0\\.0(1|09999999)[0-9]*,0\\.0(2|19999999)[0-9]*,")

# --- help: exit 0, units and an example for every command
flightsim_add_cli_test("help lists the commands, units and exit statuses" EXIT 0 ARGS --help
  STDOUT "ik.*fk.*id.*fd.*simulate.*rad.*N·m.*Exit status")
foreach(command ik fk id fd simulate)
  flightsim_add_cli_test("${command} help shows options and an example" EXIT 0
    ARGS ${command} --help STDOUT "--config.*--engine.*Example.*flightsim ${command} ")
endforeach()

# --- bad usage and bad input: exit 2, nothing on stdout
flightsim_add_cli_test("a vector with the wrong count is rejected" EXIT 2 STDOUT_EMPTY
  ARGS ik --pose 1,2,3 STDERR "--pose: expected 6 comma-separated numbers, got 3")
flightsim_add_cli_test("a state vector with the wrong count is rejected" EXIT 2 STDOUT_EMPTY
  ARGS id --q ${zeros9} --qd 0,0,0,0,0,0,0,0 --qdd ${zeros9} STDERR "--qd: expected 9.*got 8")
flightsim_add_cli_test("a non-number element is rejected with its position" EXIT 2 STDOUT_EMPTY
  ARGS ik --pose 0,0,0.1x,0,0,0 STDERR "--pose: element 3 '0\\.1x' is not a number")
flightsim_add_cli_test("an infinite element is rejected" EXIT 2 STDOUT_EMPTY
  ARGS fd --q ${zeros9} --qd ${zeros9} --F ${zeros6} --M 0,inf,0
  STDERR "--M: element 2 'inf' is not finite")
flightsim_add_cli_test("a non-positive leg length is rejected" EXIT 2 STDOUT_EMPTY
  ARGS fk --legs 1.1,1.1,1.1,-1.1,1.1,1.1 STDERR "--legs: element 4 must be a positive length")
flightsim_add_cli_test("a missing required option is rejected" EXIT 2 STDOUT_EMPTY
  ARGS fd --q ${zeros9} --qd ${zeros9} --F ${zeros6} STDERR "--M is required")
flightsim_add_cli_test("an unknown option is rejected" EXIT 2 STDOUT_EMPTY
  ARGS ik --pose ${zeros6} --bogus 1 STDERR "--bogus")
flightsim_add_cli_test("an unknown subcommand is rejected" EXIT 2 STDOUT_EMPTY
  ARGS frobnicate STDERR "not expected: frobnicate")
flightsim_add_cli_test("no subcommand is rejected" EXIT 2 STDOUT_EMPTY STDERR "a command is required")
flightsim_add_cli_test("an unknown engine is rejected" EXIT 2 STDOUT_EMPTY
  ARGS ik --pose ${zeros6} --engine fast STDERR "--engine")
flightsim_add_cli_test("a config file that is not JSON is rejected" EXIT 2 STDOUT_EMPTY
  ARGS ik --config ${fixtures}/not_json.json --pose ${zeros6} STDERR "not_json\\.json: not JSON")
flightsim_add_cli_test("a config file missing a key is rejected naming it" EXIT 2 STDOUT_EMPTY
  ARGS id --config ${fixtures}/missing_gravity.json --q ${zeros9} --qd ${zeros9} --qdd ${zeros9}
  STDERR "missing_gravity\\.json: gravity: missing key")
flightsim_add_cli_test("a config file that does not exist is rejected" EXIT 2 STDOUT_EMPTY
  ARGS ik --config ${fixtures}/does_not_exist.json --pose ${zeros6}
  STDERR "does_not_exist\\.json: cannot open")
flightsim_add_cli_test("a config path that is a directory is rejected" EXIT 2 STDOUT_EMPTY
  ARGS ik --config ${fixtures} --pose ${zeros6} STDERR "fixtures: ")

# --- numerical failures: exit 3, the reason on stderr, nothing on stdout
# Legs 0.5 and 5 m alternate: |L2 - L1| exceeds the longest platform plus base side (0.9 + 1.3 m),
# so no pose has these lengths and Newton can only stall or hit a singular Jacobian.
flightsim_add_cli_test("fk of unreachable legs fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS fk --config ${fixtures}/no_limits.json --legs 0.5,5,0.5,5,0.5,5
  STDERR "fk: numerical failure: (not converged within 50 iterations|singular leg Jacobian).*residual")
flightsim_add_cli_test("fk of legs outside the limits fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS fk --legs 5,5,5,5,5,5 STDERR "leg 1 length 5 m > leg_max 1\\.4 m")
flightsim_add_cli_test("ik of a pose outside the leg limits fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS ik --pose 0,0,0.4,0,0,0 STDERR "ik: numerical failure: pose outside the leg limits: leg 1 length 1\\.5[0-9]* m > leg_max 1\\.4 m")
flightsim_add_cli_test("ik of a pose below the leg limits fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS ik --pose 0,0,-0.3,0,0,0 STDERR "leg 6 length 0\\.8[0-9]* m < leg_min 0\\.9 m")
flightsim_add_cli_test("id of a pose outside the leg limits fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS id --config ${fixtures}/narrow_limits.json --q ${zeros9} --qd ${zeros9} --qdd ${zeros9}
  STDERR "id: numerical failure: pose outside the leg limits: leg 1 length 1\\.14[0-9]* m > leg_max 1\\.1 m")
flightsim_add_cli_test("fd of a pose outside the leg limits fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS fd --config ${fixtures}/narrow_limits.json --q ${zeros9} --qd ${zeros9} --F ${zeros6} --M 0,0,0
  STDERR "fd: numerical failure: pose outside the leg limits")

flightsim_add_cli_test("ik of a pose whose leg lengths overflow fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS ik --pose 1e200,0,0,0,0,0 STDERR "ik: numerical failure: non-finite result \\(L1 = inf\\)")
flightsim_add_cli_test("fd with forces whose sum overflows fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS fd --q ${zeros9} --qd ${zeros9} --F 1e308,1e308,1e308,1e308,1e308,1e308 --M 0,0,0
  STDERR "fd: numerical failure: non-finite result \\(qdd[1-9] = ")
flightsim_add_cli_test("fk that overflows reports divergence" EXIT 3 STDOUT_EMPTY
  ARGS fk --config ${fixtures}/no_limits.json --legs 1e300,1,1,1,1,1
  STDERR "fk: numerical failure: diverged: non-finite residual after 1 iteration")

# --- simulate
set(sim_out ${CMAKE_CURRENT_BINARY_DIR}/simulate_out)
flightsim_add_cli_test("simulate rejects a negative duration" EXIT 2 STDOUT_EMPTY
  ARGS simulate --duration -5 --no-plots --out ${sim_out}/negative
  STDERR "--duration: must be positive, got -5")
flightsim_add_cli_test("simulate rejects an infinite rate" EXIT 2 STDOUT_EMPTY
  ARGS simulate --rate inf --no-plots --out ${sim_out}/inf STDERR "--rate: value 'inf' is not finite")
flightsim_add_cli_test("simulate rejects a zero rate" EXIT 2 STDOUT_EMPTY
  ARGS simulate --rate 0 --no-plots --out ${sim_out}/zero STDERR "--rate: must be positive")
flightsim_add_cli_test("simulate rejects --scenario together with --trajectory" EXIT 2 STDOUT_EMPTY
  ARGS simulate --scenario spin --trajectory ${fixtures}/no_limits.json --out ${sim_out}/both
  STDERR "excludes")
flightsim_add_cli_test("simulate rejects an unknown scenario" EXIT 2 STDOUT_EMPTY
  ARGS simulate --scenario loop --out ${sim_out}/unknown STDERR "--scenario")
flightsim_add_cli_test("simulate writes the trajectory CSV" EXIT 0
  ARGS simulate --duration 0.1 --rate 50 --no-plots --out ${sim_out}/short
  REMOVE ${sim_out}/short FILE ${sim_out}/short/trajectory.csv
  FILE_REGEX "^t,q1,q2,q3,q4,q5,q6,q7,q8,q9,qd1,[^\n]*,L1,[^\n]*,M1,M2,M3\n0(\\.0)?,")

# Singularities (runtime/engine/conditioning.h): the torsion singularity q6 = pi/2 of the default machine
# lies outside its stroke limits, so it is reached with a file that has none.
flightsim_add_cli_test("id at a singular leg Jacobian fails numerically" EXIT 3 STDOUT_EMPTY
  ARGS id --config ${fixtures}/no_limits.json --q 0,0,0,0,0,1.5707963267948966,0,0,0 --qd ${zeros9} --qdd ${zeros9}
  STDERR "id: numerical failure: singular leg Jacobian \\(condition number")
flightsim_add_cli_test("id near a singular leg Jacobian prints flagged forces" EXIT 0
  ARGS id --config ${fixtures}/no_limits.json --q 0,0,0,0,0,1.5706,0,0,0 --qd ${zeros9} --qdd ${zeros9}
  STDOUT "\"F\":.*\"warnings\":.\"near a leg singularity" STDERR "id: warning: near a leg singularity")
flightsim_add_cli_test("fd at the gimbal singularity prints flagged accelerations" EXIT 0
  ARGS fd --q 0,0,0,0,0,0,0,1.5707963267948966,0 --qd ${zeros9} --F 466.93,466.93,466.93,466.93,466.93,466.93 --M 0,0,0
  STDOUT "\"qdd\":.*\"warnings\":.\"near the gimbal singularity" STDERR "fd: warning: near the gimbal singularity")
