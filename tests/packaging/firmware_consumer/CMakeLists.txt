# A Cortex-M4F firmware project on the installed package: configured with
# -DCMAKE_TOOLCHAIN_FILE=tests/firmware/cortex_m4f_toolchain.cmake -DCMAKE_PREFIX_PATH=<prefix>.
# The generator runs on the build machine; the solver is compiled for the target.
cmake_minimum_required(VERSION 3.25)
project(my_rig_firmware LANGUAGES CXX)

find_package(flightsim 0.1 REQUIRED)

flightsim_generate_solver(my_rig_solver CONFIG my_rig.json NAMESPACE acme::rig SCALAR float)
add_library(motion_controller STATIC motion_controller.cpp)
target_link_libraries(motion_controller PRIVATE my_rig_solver)
