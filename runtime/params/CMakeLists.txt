# flightsim_params is defined in runtime/CMakeLists.txt (sources params/*.cpp); this directory holds
# only its sources. Kept so the top-level add_subdirectory(runtime/params) configures.
