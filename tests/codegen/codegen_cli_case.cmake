# One run of a flightsim-codegen command line (ctest via `cmake -P`): checks the exact exit status and
# optional regexes on stdout and stderr, and prints all three on failure.
#   -DCOMMAND=<program>|<arg>|...   the command, arguments separated by '|'
#   -DEXPECT_EXIT=<status>
#   [-DEXPECT_STDOUT_REGEX=<regex>] [-DEXPECT_STDERR_REGEX=<regex>] [-DEXPECT_STDOUT_EXCLUDES=<regex>]
string(REPLACE "|" ";" command "${COMMAND}")
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(problems "")
if(NOT status STREQUAL "${EXPECT_EXIT}")
  string(APPEND problems "exit status ${status}, expected ${EXPECT_EXIT}\n")
endif()
if(DEFINED EXPECT_STDOUT_REGEX AND NOT out MATCHES "${EXPECT_STDOUT_REGEX}")
  string(APPEND problems "stdout does not match [${EXPECT_STDOUT_REGEX}]\n")
endif()
if(DEFINED EXPECT_STDOUT_EXCLUDES AND out MATCHES "${EXPECT_STDOUT_EXCLUDES}")
  string(APPEND problems "stdout matches [${EXPECT_STDOUT_EXCLUDES}], which it must not\n")
endif()
if(DEFINED EXPECT_STDERR_REGEX AND NOT err MATCHES "${EXPECT_STDERR_REGEX}")
  string(APPEND problems "stderr does not match [${EXPECT_STDERR_REGEX}]\n")
endif()
if(problems)
  message(FATAL_ERROR "${command}\n${problems}--- stdout:\n${out}\n--- stderr:\n${err}")
endif()
