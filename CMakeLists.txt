# flightsim-codegen: symbolic code generation for the 9-DOF spinning flight simulator.
cmake_minimum_required(VERSION 3.25)
project(flightsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLIGHTSIM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(FLIGHTSIM_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FLIGHTSIM_WERROR "Treat warnings as errors" OFF)
option(FLIGHTSIM_REGENERATE "Regenerate the solvers at build time (OFF: use the committed generated/)" ON)
option(FLIGHTSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

include(cmake/FlightsimHelpers.cmake)
include(cmake/FlightsimGenerateSolver.cmake)
set(FLIGHTSIM_TEMPLATE_DIR ${PROJECT_SOURCE_DIR}/templates)

if(FLIGHTSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(generator)
add_subdirectory(generated)
add_subdirectory(runtime)

if(FLIGHTSIM_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()

if(FLIGHTSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

install(TARGETS flightsim flightsim-codegen)
install(DIRECTORY generated/flightsim DESTINATION include)
