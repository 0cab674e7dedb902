# Import tests: the genhexkins HAL reader, the convention conversion, LinuxCNC's default machine checked
# against genhexkins' own leg-length formula, and `flightsim import genhexkins` in process.
flightsim_add_catch_test(import_test
  SOURCES genhexkins_hal_test.cpp genhexkins_convention_test.cpp linuxcnc_default_test.cpp import_cli_test.cpp
  LIBRARIES flightsim_cli fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(import_test PRIVATE FLIGHTSIM_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
