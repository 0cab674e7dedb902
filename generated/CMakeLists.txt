add_library(flightsim_generated INTERFACE)
add_library(flightsim::generated ALIAS flightsim_generated)
target_include_directories(flightsim_generated INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flightsim_generated INTERFACE Eigen3::Eigen)
