# run(<command> <arg>...): runs a command in a cmake -P script; its stdout and stderr end up in
# run_output, and a non-zero exit stops the script with the command line and what it printed.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    list(JOIN ARGN " " command)
    get_filename_component(script "${CMAKE_SCRIPT_MODE_FILE}" NAME_WE)
    message(FATAL_ERROR "${script}: `${command}` failed (${status}):\n${out}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()
