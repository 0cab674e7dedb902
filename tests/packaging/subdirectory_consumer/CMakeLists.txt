# A user's project that builds the generator from a copy of this repository (add_subdirectory) and
# generates its own float solver from its own parameter file. The README's first embedding example.
cmake_minimum_required(VERSION 3.25)
project(my_rig LANGUAGES CXX)

set(FLIGHTSIM_SOURCE_DIR "" CACHE PATH "Where the flightsim-codegen repository is")
set(FLIGHTSIM_GENERATOR_ONLY ON)   # only flightsim-codegen: no CLI, runtime, tests or benchmarks
add_subdirectory(${FLIGHTSIM_SOURCE_DIR} flightsim EXCLUDE_FROM_ALL)

flightsim_generate_solver(my_rig_solver CONFIG my_rig.json NAMESPACE acme::rig SCALAR float)
add_executable(my_rig main.cpp)
target_link_libraries(my_rig PRIVATE my_rig_solver)
