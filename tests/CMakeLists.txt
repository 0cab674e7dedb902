# Tests: one Catch2 executable per area (see cmake/FlightsimHelpers.cmake), CLI tests via add_test.
add_library(flightsim_test_main OBJECT main.cpp)
target_link_libraries(flightsim_test_main PUBLIC Catch2::Catch2)
target_compile_features(flightsim_test_main PUBLIC cxx_std_20)

# @sym-tests
# @codegen-tests
# @generated-tests
# @reference-tests
# @crosscheck-tests
# @simulation-tests
# @cli-tests
add_subdirectory(cli)
