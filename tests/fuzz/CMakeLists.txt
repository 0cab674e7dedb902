# Fuzzing of the user-input parsers: the corpus replay test (always, with the project's compiler) and,
# with FLIGHTSIM_BUILD_FUZZERS=ON and clang, one libFuzzer executable per parser (.ci/fuzz.sh runs them).

flightsim_add_catch_test(fuzz_replay_test
  SOURCES replay_test.cpp fuzz_inputs.cpp
  LIBRARIES flightsim_cli fmt::fmt)
target_compile_definitions(fuzz_replay_test PRIVATE FLIGHTSIM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(NOT FLIGHTSIM_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLIGHTSIM_BUILD_FUZZERS needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Only the parsers and the harness get coverage instrumentation, not the whole project, so a fuzz
# build compiles a handful of files and the regular targets stay as they are.
set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_library(flightsim_fuzz_parsers OBJECT
  fuzz_inputs.cpp
  ${PROJECT_SOURCE_DIR}/runtime/cli/vector_argument.cpp
  ${PROJECT_SOURCE_DIR}/params/fields.cpp
  ${PROJECT_SOURCE_DIR}/params/hexagon.cpp
  ${PROJECT_SOURCE_DIR}/params/json_locator.cpp
  ${PROJECT_SOURCE_DIR}/params/params.cpp
  ${PROJECT_SOURCE_DIR}/params/params_checks.cpp
  ${PROJECT_SOURCE_DIR}/runtime/motion/cubic_spline.cpp
  ${PROJECT_SOURCE_DIR}/runtime/motion/trajectory_file.cpp
)
target_include_directories(flightsim_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(flightsim_fuzz_parsers PUBLIC cxx_std_20)
target_compile_options(flightsim_fuzz_parsers PUBLIC -fsanitize=fuzzer-no-link ${fuzz_sanitizers})
target_link_libraries(flightsim_fuzz_parsers PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)

foreach(parser params vector trajectory)
  add_executable(fuzz_${parser} fuzz_${parser}.cpp)
  target_link_libraries(fuzz_${parser} PRIVATE flightsim_fuzz_parsers)
  target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  flightsim_set_warnings(fuzz_${parser})
endforeach()
