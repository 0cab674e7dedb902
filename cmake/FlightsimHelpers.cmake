# Helper functions shared by every CMakeLists.txt of the project.

# The project's warning set; -Werror when FLIGHTSIM_WERROR is ON.
function(flightsim_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s own string concatenation
  # (GCC bug 105329); they are not about our code, so they must not fail a -Werror build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(FLIGHTSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One Catch2 (v2) test executable linked with the shared test main, its cases discovered by ctest.
function(flightsim_add_catch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE flightsim_test_main Catch2::Catch2 ${ARG_LIBRARIES})
  target_compile_features(${name} PRIVATE cxx_std_20)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  flightsim_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endfunction()
