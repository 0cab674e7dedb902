# A user's project that uses an installed flightsim package (cmake --install, then
# -DCMAKE_PREFIX_PATH=<prefix>) and generates its own float solver from its own parameter file.
# The README's second embedding example.
cmake_minimum_required(VERSION 3.25)
project(my_rig LANGUAGES CXX)

find_package(flightsim 0.1 REQUIRED)

flightsim_generate_solver(my_rig_solver CONFIG my_rig.json NAMESPACE acme::rig SCALAR float)
add_executable(my_rig main.cpp)
target_link_libraries(my_rig PRIVATE my_rig_solver)
