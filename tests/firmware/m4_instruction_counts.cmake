# Firmware - included by check_cortex_m4f.cmake when -DQEMU=... is given: links the solver object with
# the probe (m4_probe.cpp, m4_startup.cpp, mps2_an386.ld) into an image for QEMU's mps2-an386 board,
# runs it there and on the host (HOST_PROBE, the same probe built for the host) and lets
# m4_instruction_counts.py check the results and count the instructions of every call.
# Needs QEMU, PYTHON, HOST_PROBE; defines instructions_<function> ("mean (min–max)") and
# library_instructions_<function> (the mean spent in newlib) for the table.

function(firmware_count_instructions object out_dir)
  foreach(var QEMU PYTHON HOST_PROBE)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "check_cortex_m4f.cmake: -D${var}=... is required with -DQEMU")
    endif()
  endforeach()
  set(here "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
  set(probe_objects "")
  foreach(source m4_probe m4_startup)
    # NDEBUG: the probe's own Eigen asserts would pull newlib's abort and its syscalls into the image.
    execute_process(
      COMMAND "${CXX}" ${FLAGS} -DNDEBUG ${include_flags} -c "${here}/${source}.cpp" -o "${out_dir}/${source}.o"
      RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR "check_cortex_m4f: compiling ${source}.cpp failed:\n${output}")
    endif()
    list(APPEND probe_objects "${out_dir}/${source}.o")
  endforeach()
  set(image "${out_dir}/m4_probe.elf")
  execute_process(
    COMMAND "${CXX}" ${FLAGS} -nostartfiles -T "${here}/mps2_an386.ld" ${probe_objects} "${object}"
            -Wl,--start-group -lm -lc -lgcc -Wl,--end-group -o "${image}"
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_cortex_m4f: linking ${image} failed:\n${output}")
  endif()
  execute_process(COMMAND "${HOST_PROBE}" OUTPUT_FILE "${out_dir}/host_output.txt" RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_cortex_m4f: the host probe ${HOST_PROBE} failed (${status})")
  endif()
  set(counts_file "${out_dir}/instruction_counts.txt")
  execute_process(
    COMMAND "${PYTHON}" "${here}/m4_instruction_counts.py" --qemu "${QEMU}" --nm "${NM}" --elf "${image}"
            --host-output "${out_dir}/host_output.txt" --work "${out_dir}" --out "${counts_file}"
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  message("${output}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "check_cortex_m4f: the instruction count on QEMU failed")
  endif()
  file(STRINGS "${counts_file}" lines)
  foreach(line IN LISTS lines)
    if(line MATCHES "^([a-z_0-9]+) ([0-9]+) ([0-9]+) ([0-9]+) ([0-9]+)$")
      set(library_instructions_${CMAKE_MATCH_1} "${CMAKE_MATCH_5}" PARENT_SCOPE)
      if(CMAKE_MATCH_3 STREQUAL CMAKE_MATCH_4)
        set(instructions_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}" PARENT_SCOPE)
      else()
        set(instructions_${CMAKE_MATCH_1} "${CMAKE_MATCH_2} (${CMAKE_MATCH_3}–${CMAKE_MATCH_4})" PARENT_SCOPE)
      endif()
    endif()
  endforeach()
endfunction()
