# flightsim-codegen: symbolic code generation for the 9-DOF spinning flight simulator.
cmake_minimum_required(VERSION 3.25)
project(flightsim VERSION 0.1.0 LANGUAGES CXX)

# PROJECT_BINARY_DIR, not CMAKE_BINARY_DIR: inside a user's build (add_subdirectory) the tools stay in
# this project's own binary folder, next to the templates they read (see generator/CMakeLists.txt).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLIGHTSIM_GENERATOR_ONLY
       "Build only flightsim-codegen and flightsim_generate_solver() (no CLI, runtime, tests or benchmarks)" OFF)
if(FLIGHTSIM_GENERATOR_ONLY)
  set(flightsim_full_default OFF)
else()
  set(flightsim_full_default ${PROJECT_IS_TOP_LEVEL})
endif()
option(FLIGHTSIM_BUILD_TESTS "Build the test suite" ${flightsim_full_default})
option(FLIGHTSIM_BUILD_BENCHMARKS "Build the benchmarks" ${flightsim_full_default})
# The 3-D page of `flightsim simulate` and `flightsim view` (viewer/); needs node and npm at build time.
# ON for the full build; OFF inside a user's add_subdirectory and with FLIGHTSIM_GENERATOR_ONLY.
option(FLIGHTSIM_VIEWER "Build the 3-D viewer page into flightsim (OFF: view.html is not written)"
       ${flightsim_full_default})
option(FLIGHTSIM_WERROR "Treat warnings as errors" OFF)
option(FLIGHTSIM_REGENERATE "Regenerate the solvers at build time (OFF: use the committed generated/)" ON)
option(FLIGHTSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Inside a user's project (add_subdirectory) their `cmake --install` must not install our tools.
option(FLIGHTSIM_INSTALL "Add the install rules and the CMake package (cmake --install)" ${PROJECT_IS_TOP_LEVEL})
if(FLIGHTSIM_GENERATOR_ONLY AND (FLIGHTSIM_BUILD_TESTS OR FLIGHTSIM_BUILD_BENCHMARKS))
  message(FATAL_ERROR "FLIGHTSIM_GENERATOR_ONLY=ON builds no tests or benchmarks: "
                      "turn FLIGHTSIM_BUILD_TESTS and FLIGHTSIM_BUILD_BENCHMARKS off")
endif()

# What the generator itself needs (parameter files: nlohmann-json and Eigen; the emitter: fmt; its
# command line: CLI11). The flightsim CLI and the runtime need nothing more.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

include(cmake/FlightsimHelpers.cmake)
include(cmake/FlightsimGenerateSolver.cmake)

if(FLIGHTSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# params/ first: the parameter library both the generator and the runtime link. runtime/ defines
# nothing with FLIGHTSIM_GENERATOR_ONLY; it comes after the generator, whose solvers for 0-2 rings
# it generates at build time (flightsim_generate_solver needs the generator target).
add_subdirectory(params)
if(NOT FLIGHTSIM_GENERATOR_ONLY)
  add_subdirectory(viewer)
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

if(FLIGHTSIM_INSTALL)
  include(cmake/FlightsimInstall.cmake)
endif()
