# Packaging - installs the build into a prefix, moves the prefix, and checks that what is installed
# works from its new place and holds no path of the build, the source or the first prefix.
# cmake -DBUILD_DIR=dir -DSOURCE_DIR=repository -DWORK_DIR=dir -P install_case.cmake
# Leaves the moved prefix in WORK_DIR/prefix for the consumer tests (ctest fixture flightsim_installed).
cmake_minimum_required(VERSION 3.25)

include(${CMAKE_CURRENT_LIST_DIR}/run_checked.cmake)

set(staging ${WORK_DIR}/staging)
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${staging})
file(RENAME ${staging} ${prefix})

foreach(file bin/flightsim-codegen lib/cmake/flightsim/flightsimConfig.cmake
             lib/cmake/flightsim/flightsimConfigVersion.cmake lib/cmake/flightsim/flightsimTargets.cmake
             lib/cmake/flightsim/FlightsimGenerateSolver.cmake share/flightsim/templates/header.h.tmpl
             include/flightsim/default_solver.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "install_case: ${file} is not installed")
  endif()
endforeach()

# The moved generator finds the moved templates (not the source tree's) and writes the committed solvers.
run(${prefix}/bin/flightsim-codegen --help)
string(FIND "${run_output}" "here ${prefix}/share/flightsim/templates" where)
if(where EQUAL -1)
  message(FATAL_ERROR "install_case: the moved generator does not default to ${prefix}/share/flightsim/templates:\n"
                      "${run_output}")
endif()
run(${prefix}/bin/flightsim-codegen --check ${SOURCE_DIR}/generated)

# No absolute path may be baked into the package files.
file(GLOB package_files ${prefix}/lib/cmake/flightsim/*.cmake)
foreach(file IN LISTS package_files)
  file(READ ${file} text)
  foreach(path ${staging} ${BUILD_DIR} ${SOURCE_DIR})
    string(FIND "${text}" "${path}" where)
    if(NOT where EQUAL -1)
      message(FATAL_ERROR "install_case: ${file} contains the absolute path ${path}")
    endif()
  endforeach()
endforeach()
message(STATUS "installed into ${staging}, moved to ${prefix}: the generator runs from there")
