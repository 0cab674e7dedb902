# flightsim_params: the parameter schema, its JSON loader and the value types every layer shares
# (namespace flightsim::params). No generated code: the generator links it too.

add_library(flightsim_params STATIC
  fields.cpp
  hexagon.cpp
  json_locator.cpp
  params.cpp
  params_checks.cpp
)
add_library(flightsim::params ALIAS flightsim_params)
target_include_directories(flightsim_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(flightsim_params PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(flightsim_params PUBLIC cxx_std_20)
flightsim_set_warnings(flightsim_params)
