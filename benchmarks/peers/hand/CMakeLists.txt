# Hand-written peer: a header-only fixed-size Eigen solver of the default machine (no CAS, always
# available). INTERFACE target flightsim_peer_hand exposes it as "peers/hand/hand_solver.hpp".
add_library(flightsim_peer_hand INTERFACE)
add_library(flightsim::peer_hand ALIAS flightsim_peer_hand)
target_include_directories(flightsim_peer_hand INTERFACE ${PROJECT_SOURCE_DIR}/benchmarks)
target_link_libraries(flightsim_peer_hand INTERFACE Eigen3::Eigen)
target_compile_definitions(flightsim_peer_hand INTERFACE FLIGHTSIM_HAVE_HAND_PEER=1)
