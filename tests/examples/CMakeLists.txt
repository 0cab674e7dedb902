# The example machines of examples/ (README "Your own machine"): every file there is valid.
flightsim_add_catch_test(examples_test
  SOURCES examples_test.cpp
  LIBRARIES flightsim_cli fmt::fmt)
target_compile_definitions(examples_test PRIVATE FLIGHTSIM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
