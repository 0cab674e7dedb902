# Runtime: the numeric reference, the engine facade, motion sources, outputs, the simulate
# pipeline and the flightsim CLI (one folder per layer; see README "How it is built").
# Include root is the project root: #include "runtime/engine/solver.h".

# FLIGHTSIM_GENERATOR_ONLY: the generator needs nothing of the runtime (params/ is its own library).
if(FLIGHTSIM_GENERATOR_ONLY)
  return()
endif()

# --- The generated engine's solvers, one per ring count (generated_engine.cpp dispatches on it): the
# committed generated/flightsim/solver.hpp for three rings, and for 0, 1 and 2 rings the runtime-
# parameter solvers generated at build time from engine/variants/rings_N.json (the default machine
# with that many rings; every value is a runtime input, so only the ring count matters). Each is
# wrapped by its own translation unit from engine/variant.cpp.in.
set(flightsim_variant_sources)
foreach(rings 0 1 2 3)
  if(rings EQUAL 3)
    set(VARIANT_HEADER flightsim/solver.hpp)
    set(VARIANT_NAMESPACE gen)
  else()
    set(VARIANT_HEADER solver_rings_${rings}.hpp)
    set(VARIANT_NAMESPACE gen_rings_${rings})
    flightsim_generate_solver(flightsim_solver_rings_${rings}
      CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/engine/variants/rings_${rings}.json
      NAME solver_rings_${rings} NAMESPACE flightsim::gen_rings_${rings} PARAMETERIZED)
  endif()
  set(VARIANT_RINGS ${rings})
  configure_file(engine/variant.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/engine_variants/variant_${rings}_rings.cpp @ONLY)
  list(APPEND flightsim_variant_sources ${CMAKE_CURRENT_BINARY_DIR}/engine_variants/variant_${rings}_rings.cpp)
endforeach()

# --- The workspace scans' kernels (runtime/workspace/scan_kernels.cpp): the limits of the Stewart
# platform alone, so one runtime-parameter hexapod solver serves every ring count; only the functions
# the scans call, which are emitted on request.
flightsim_generate_solver(flightsim_workspace_scan_kernels
  CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/engine/variants/rings_0.json
  NAME workspace_scan_kernels NAMESPACE flightsim::gen_workspace_scan PARAMETERIZED
  FUNCTIONS stroke_margin geometric_margin inverse_condition)

# --- flightsim_runtime: reference model, engine, motion sources, outputs, the simulate pipeline
add_library(flightsim_runtime STATIC
  reference/fk_algorithms.cpp
  reference/mechanism.cpp
  reference/reference_assembly_mode.cpp
  reference/reference_body_motion.cpp
  reference/reference_dynamics.cpp
  reference/reference_forward_kinematics.cpp
  reference/reference_kinematics.cpp
  # engine: the Solver facade over the generated or the reference engine, conditioning
  engine/conditioning.cpp
  engine/generated_engine.cpp
  ${flightsim_variant_sources}
  engine/solver.cpp
  # motion: motion sources (scenarios, trajectory files, the closed-loop integrator) and sampling
  motion/closed_loop.cpp
  motion/cubic_spline.cpp
  motion/sampling.cpp
  motion/scenario.cpp
  motion/trajectory_file.cpp
  # output: trajectory.csv, the report, the figures
  output/figures.cpp
  output/float_pack.cpp
  output/mechanism_view.cpp
  output/report.cpp
  output/tracking_figure.cpp
  output/tracking_report.cpp
  output/trajectory_csv.cpp
  output/view_geometry.cpp
  output/view_page.cpp
  output/workspace_figures.cpp
  output/workspace_json.cpp
  output/workspace_report.cpp
  # io: files and child processes
  io/output_file.cpp
  io/run_program.cpp
  # import: other programs' machine descriptions (LinuxCNC genhexkins HAL files)
  import/genhexkins_convention.cpp
  import/genhexkins_hal.cpp
  # pipeline: flightsim simulate, motion source -> samples -> outputs; flightsim view
  pipeline/simulate.cpp
  pipeline/view_pose.cpp
  # workspace: the limits of a parameter file as margins of a pose, single-DOF excursions, workspace
  # scans and the datasheet (flightsim workspace)
  workspace/datasheet.cpp
  workspace/excursions.cpp
  workspace/grid.cpp
  workspace/limits.cpp
  workspace/pose_evaluation.cpp
  workspace/region.cpp
  workspace/scan_kernels.cpp
  workspace/segment_distance.cpp
)
add_library(flightsim::runtime ALIAS flightsim_runtime)
if(FLIGHTSIM_SANITIZE)
  # The scan kernels on packets are the longest straight-line functions of the project: instrumented,
  # this one file compiled for more than 24 min (ASan + UBSan, -O1 -g1; more than 4 min with UBSan
  # alone) against 37 s without. It stays uninstrumented; the code around it is checked, and the same
  # kernels are instrumented in scalar form in workspace_margin_test.
  set_source_files_properties(workspace/scan_kernels.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=all)
endif()
target_link_libraries(flightsim_runtime
  PUBLIC flightsim_params Eigen3::Eigen flightsim_generated
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json flightsim_viewer_page
          flightsim_solver_rings_0 flightsim_solver_rings_1 flightsim_solver_rings_2
          flightsim_workspace_scan_kernels)
flightsim_set_warnings(flightsim_runtime)

# --- flightsim: the CLI (a library, so that its tests link what the executable runs)
add_library(flightsim_cli STATIC
  cli/app.cpp
  cli/command_line.cpp
  cli/command_table.cpp
  cli/commands.cpp
  cli/forward_options.cpp
  cli/import_command.cpp
  cli/leg_limit_check.cpp
  cli/progress_bar.cpp
  cli/usage_hints.cpp
  cli/vector_argument.cpp
  cli/workspace_command.cpp
)
target_link_libraries(flightsim_cli
  PUBLIC flightsim_runtime
  PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
flightsim_set_warnings(flightsim_cli)
add_executable(flightsim cli/main.cpp)
target_link_libraries(flightsim PRIVATE flightsim_cli)
flightsim_set_warnings(flightsim)
