# Runs one flightsim command line and checks its exit status, stdout and stderr (cmake -P script).
#
#   cmake -DCOMMAND=prog|arg|... -DEXPECT_EXIT=N
#         [-DEXPECT_STDOUT_REGEX=re] [-DEXPECT_STDERR_REGEX=re] [-DEXPECT_STDOUT_EMPTY=ON]
#         [-DSETUP_COMMAND=prog|arg|...] [-DREMOVE_BEFORE=path]
#         [-DEXPECT_FILE=path] [-DEXPECT_FILE_REGEX=re] [-DEXPECT_TINY=key:k|key:k...]
#         -P run_cli_case.cmake
#
# Arguments are separated by '|' because ';' would be split by add_test and ',' is the
# vector separator. SETUP_COMMAND, when given, must exit 0 and print one JSON object; every
# "@KEY@" in COMMAND is then replaced by the comma-separated numbers of its array "KEY", copied
# as printed (round-trip precision), so round trips such as ik -> fk run on exact values.
# REMOVE_BEFORE is deleted before the run, so EXPECT_FILE cannot be left over from an earlier run.
# EXPECT_TINY "key:k" requires every number of stdout's JSON value "key" (a number or an array of
# numbers) to be below 10^-k in magnitude; CMake has no floating point, so this reads the exponent
# of nlohmann::json's output (0.0, or d.ddd...e-NN with 1 <= d.ddd < 10: |x| < 10^-k iff NN > k).

cmake_minimum_required(VERSION 3.25)

foreach(required COMMAND EXPECT_EXIT)
  if(NOT DEFINED ${required})
    message(FATAL_ERROR "run_cli_case.cmake: -D${required}=... is required")
  endif()
endforeach()

# Runs `joined` ('|'-separated); sets <prefix>_EXIT, <prefix>_OUT, <prefix>_ERR in the caller.
function(run_command joined prefix)
  string(REPLACE "|" ";" argv "${joined}")
  execute_process(COMMAND ${argv}
    RESULT_VARIABLE exit_status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${prefix}_EXIT "${exit_status}" PARENT_SCOPE)
  set(${prefix}_OUT "${out}" PARENT_SCOPE)
  set(${prefix}_ERR "${err}" PARENT_SCOPE)
endfunction()

# Sets `result` to TRUE when the JSON number text `number` is below 10^-`digits` in magnitude.
function(is_tiny number digits result)
  set(tiny FALSE)
  if(number MATCHES "^-?0(\\.0*)?$")
    set(tiny TRUE)
  elseif(number MATCHES "^-?[1-9](\\.[0-9]*)?e-([0-9]+)$")
    if(CMAKE_MATCH_2 GREATER digits)
      set(tiny TRUE)
    endif()
  endif()
  set(${result} ${tiny} PARENT_SCOPE)
endfunction()

function(fail_case what)
  message(FATAL_ERROR "${what}\n"
    "command: ${COMMAND}\n"
    "exit status: ${RUN_EXIT} (expected ${EXPECT_EXIT})\n"
    "--- stdout ---\n${RUN_OUT}\n--- stderr ---\n${RUN_ERR}")
endfunction()

set(command_line "${COMMAND}")
if(DEFINED SETUP_COMMAND)
  run_command("${SETUP_COMMAND}" SETUP)
  if(NOT SETUP_EXIT STREQUAL "0")
    message(FATAL_ERROR "setup command failed (exit ${SETUP_EXIT}): ${SETUP_COMMAND}\n"
      "--- stdout ---\n${SETUP_OUT}\n--- stderr ---\n${SETUP_ERR}")
  endif()
  string(REGEX MATCHALL "@[A-Za-z_]+@" placeholders "${command_line}")
  list(REMOVE_DUPLICATES placeholders)
  foreach(placeholder IN LISTS placeholders)
    string(REPLACE "@" "" key "${placeholder}")
    if(NOT SETUP_OUT MATCHES "\"${key}\":\\[([^]]*)\\]")
      message(FATAL_ERROR "setup output has no array \"${key}\":\n${SETUP_OUT}")
    endif()
    string(REPLACE "${placeholder}" "${CMAKE_MATCH_1}" command_line "${command_line}")
  endforeach()
  set(COMMAND "${command_line}")
endif()

if(DEFINED REMOVE_BEFORE)
  file(REMOVE_RECURSE "${REMOVE_BEFORE}")
endif()
run_command("${command_line}" RUN)

if(NOT RUN_EXIT STREQUAL "${EXPECT_EXIT}")
  fail_case("wrong exit status")
endif()
if(DEFINED EXPECT_STDOUT_REGEX AND NOT RUN_OUT MATCHES "${EXPECT_STDOUT_REGEX}")
  fail_case("stdout does not match: ${EXPECT_STDOUT_REGEX}")
endif()
if(DEFINED EXPECT_STDERR_REGEX AND NOT RUN_ERR MATCHES "${EXPECT_STDERR_REGEX}")
  fail_case("stderr does not match: ${EXPECT_STDERR_REGEX}")
endif()
if(DEFINED EXPECT_TINY)
  string(REPLACE "|" ";" tiny_checks "${EXPECT_TINY}")
  foreach(check IN LISTS tiny_checks)
    string(REPLACE ":" ";" check "${check}")
    list(GET check 0 key)
    list(GET check 1 digits)
    # Two ifs, not OR: if() evaluates both MATCHES and the second would overwrite CMAKE_MATCH_1.
    if(RUN_OUT MATCHES "\"${key}\":\\[([^]]*)\\]")
      string(REPLACE "," ";" numbers "${CMAKE_MATCH_1}")
    elseif(RUN_OUT MATCHES "\"${key}\":([^],}]*)")
      set(numbers "${CMAKE_MATCH_1}")
    else()
      fail_case("stdout has no value \"${key}\"")
    endif()
    foreach(number IN LISTS numbers)
      is_tiny("${number}" "${digits}" tiny)
      if(NOT tiny)
        fail_case("\"${key}\" has ${number}, not below 1e-${digits} in magnitude")
      endif()
    endforeach()
  endforeach()
endif()
if(EXPECT_STDOUT_EMPTY AND NOT RUN_OUT STREQUAL "")
  fail_case("stdout should be empty (no result may be printed on failure)")
endif()
if(DEFINED EXPECT_FILE)
  if(NOT EXISTS "${EXPECT_FILE}")
    fail_case("expected file was not written: ${EXPECT_FILE}")
  endif()
  if(DEFINED EXPECT_FILE_REGEX)
    file(READ "${EXPECT_FILE}" file_text)
    if(NOT file_text MATCHES "${EXPECT_FILE_REGEX}")
      fail_case("${EXPECT_FILE} does not match: ${EXPECT_FILE_REGEX}")
    endif()
  endif()
endif()
