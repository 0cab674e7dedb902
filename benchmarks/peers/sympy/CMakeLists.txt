# SymPy peer: generate_sympy_solver.py runs at build time; INTERFACE target flightsim_peer_sympy exposes
# ${CMAKE_BINARY_DIR}/peers/sympy/sympy_solver.hpp as "peers/sympy/sympy_solver.hpp".

# Debian's interpreter first: a `python3` earlier on PATH (pyenv shim, venv) usually lacks sympy.
find_program(FLIGHTSIM_PEER_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FLIGHTSIM_PEER_PYTHON3)
  find_program(FLIGHTSIM_PEER_PYTHON3 NAMES python3)
endif()
set(sympy_ok FALSE)
if(FLIGHTSIM_PEER_PYTHON3)
  execute_process(COMMAND ${FLIGHTSIM_PEER_PYTHON3} -c "import sympy"
                  RESULT_VARIABLE sympy_import_result OUTPUT_QUIET ERROR_QUIET)
  if(sympy_import_result EQUAL 0)
    set(sympy_ok TRUE)
  endif()
endif()
if(NOT sympy_ok)
  message(STATUS "python3-sympy not found: the SymPy peer is skipped (apt-get install python3-sympy)")
  return()
endif()

set(out_dir ${CMAKE_BINARY_DIR}/peers/sympy)
add_custom_command(
  OUTPUT ${out_dir}/sympy_solver.hpp ${out_dir}/sympy_ops.json
  COMMAND ${FLIGHTSIM_PEER_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/generate_sympy_solver.py
          --out ${out_dir} ${FLIGHTSIM_PEER_PARAMS_ARGS}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generate_sympy_solver.py ${FLIGHTSIM_PEER_PARAMS_FILE}
  COMMENT "SymPy peer: deriving and CSE'ing the solver (some seconds)"
  VERBATIM)
add_custom_target(flightsim_peer_sympy_header DEPENDS ${out_dir}/sympy_solver.hpp)

add_library(flightsim_peer_sympy INTERFACE)
add_library(flightsim::peer_sympy ALIAS flightsim_peer_sympy)
add_dependencies(flightsim_peer_sympy flightsim_peer_sympy_header)
target_include_directories(flightsim_peer_sympy INTERFACE ${CMAKE_BINARY_DIR})
target_link_libraries(flightsim_peer_sympy INTERFACE Eigen3::Eigen)
target_compile_definitions(flightsim_peer_sympy INTERFACE FLIGHTSIM_HAVE_SYMPY_PEER=1)
