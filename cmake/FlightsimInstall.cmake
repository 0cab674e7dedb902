# cmake --install: the tools, the templates, the committed solvers and a relocatable CMake package.
#
#   <prefix>/bin/flightsim-codegen (and flightsim unless FLIGHTSIM_GENERATOR_ONLY)
#   <prefix>/share/flightsim/templates/*.tmpl     found by the generator relative to its own binary
#   <prefix>/include/flightsim/*.hpp               the committed solvers (target flightsim::generated)
#   <prefix>/lib/cmake/flightsim/                  flightsimConfig.cmake, flightsimConfigVersion.cmake,
#                                                  the exported targets and flightsim_generate_solver()
#
# Nothing installed holds an absolute path: the package config derives every location from its own,
# so the prefix can be moved or copied as a whole (tests/packaging checks both).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(flightsim_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/flightsim)
set(flightsim_templates_dir ${CMAKE_INSTALL_DATADIR}/flightsim/templates)
if(NOT CMAKE_INSTALL_BINDIR STREQUAL "bin" OR NOT CMAKE_INSTALL_DATADIR STREQUAL "share")
  # The generator looks for ../share/flightsim/templates next to itself (generator/templates_location.cpp).
  message(FATAL_ERROR "flightsim: CMAKE_INSTALL_BINDIR must be bin and CMAKE_INSTALL_DATADIR share "
                      "(the generator finds its templates at ../share/flightsim/templates)")
endif()

set(flightsim_installed_targets flightsim-codegen flightsim_eigen flightsim_generated)
if(TARGET flightsim)
  list(APPEND flightsim_installed_targets flightsim)
endif()
install(TARGETS ${flightsim_installed_targets} EXPORT flightsimTargets)
install(EXPORT flightsimTargets NAMESPACE flightsim:: DESTINATION ${flightsim_package_dir})
install(DIRECTORY templates/ DESTINATION ${flightsim_templates_dir} FILES_MATCHING PATTERN "*.tmpl")
install(DIRECTORY generated/flightsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

configure_package_config_file(cmake/flightsimConfig.cmake.in ${PROJECT_BINARY_DIR}/flightsimConfig.cmake
  INSTALL_DESTINATION ${flightsim_package_dir}
  PATH_VARS flightsim_templates_dir)
# A build-machine tool and headers: a cross build for a 32-bit target (Cortex-M4F) may use a 64-bit
# host's install, so the version file must not compare pointer sizes.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flightsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/flightsimConfig.cmake ${PROJECT_BINARY_DIR}/flightsimConfigVersion.cmake
              cmake/FlightsimGenerateSolver.cmake
        DESTINATION ${flightsim_package_dir})
