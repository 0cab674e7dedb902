# The C++ sources follow the repository's .clang-format. Checked by Debian 12's clang-format 14 only:
# other versions format some constructs differently, so with them the test would judge the tool, not
# the code. The committed generated/ headers and the golden emitter outputs are the emitter's text and
# are not reformatted (tests/codegen/golden has its own .clang-format that disables formatting).
find_program(FLIGHTSIM_CLANG_FORMAT clang-format-14)
if(NOT FLIGHTSIM_CLANG_FORMAT)
  message(STATUS "clang-format-14 not found: no format check (apt-get install clang-format-14)")
  return()
endif()
set(formatted_dirs benchmarks generator params runtime tests)
set(patterns)
foreach(dir IN LISTS formatted_dirs)
  list(APPEND patterns ${PROJECT_SOURCE_DIR}/${dir}/*.cpp ${PROJECT_SOURCE_DIR}/${dir}/*.h
       ${PROJECT_SOURCE_DIR}/${dir}/*.hpp)
endforeach()
file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS ${patterns})
list(FILTER formatted_sources EXCLUDE REGEX "/tests/codegen/golden/")
add_test(NAME format.clang_format COMMAND ${FLIGHTSIM_CLANG_FORMAT} --dry-run -Werror ${formatted_sources}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
