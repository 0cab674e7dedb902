# Packaging: separate consumer projects, built out of tree as a user would (README, "Embedding a
# solver in your build"): add_subdirectory with FLIGHTSIM_GENERATOR_ONLY, find_package of an installed
# and moved prefix, and a Cortex-M4F firmware project on that prefix.
add_executable(relative_difference relative_difference.cpp)
flightsim_set_warnings(relative_difference)

set(packaging_work ${CMAKE_CURRENT_BINARY_DIR})
set(consumer_args
  -DMAIN=${CMAKE_CURRENT_SOURCE_DIR}/consumer_main.cpp -DPARAMS=${CMAKE_CURRENT_SOURCE_DIR}/my_rig.json
  -DCLI=$<TARGET_FILE:flightsim> -DCOMPARE=$<TARGET_FILE:relative_difference> -DGENERATOR=${CMAKE_GENERATOR}
  -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})

add_test(NAME packaging.install_and_move_prefix
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${packaging_work}/install -P ${CMAKE_CURRENT_SOURCE_DIR}/install_case.cmake)
set_tests_properties(packaging.install_and_move_prefix PROPERTIES FIXTURES_SETUP flightsim_installed)

add_test(NAME packaging.add_subdirectory_consumer
  COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/subdirectory_consumer
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${packaging_work}/subdirectory ${consumer_args}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_case.cmake)
add_test(NAME packaging.find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DMODE=package -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
          -DPREFIX=${packaging_work}/install/prefix -DWORK_DIR=${packaging_work}/package ${consumer_args}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_case.cmake)
set_tests_properties(packaging.find_package_consumer PROPERTIES FIXTURES_REQUIRED flightsim_installed)

find_program(FLIGHTSIM_ARM_CXX arm-none-eabi-g++)
find_program(FLIGHTSIM_ARM_NM arm-none-eabi-nm)
if(FLIGHTSIM_ARM_CXX AND FLIGHTSIM_ARM_NM)
  add_test(NAME packaging.firmware_consumer_cortex_m4f
    COMMAND ${CMAKE_COMMAND} -DMODE=firmware -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer
            -DPREFIX=${packaging_work}/install/prefix -DWORK_DIR=${packaging_work}/firmware ${consumer_args}
            -DTOOLCHAIN=${PROJECT_SOURCE_DIR}/tests/firmware/cortex_m4f_toolchain.cmake -DNM=${FLIGHTSIM_ARM_NM}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_case.cmake)
  set_tests_properties(packaging.firmware_consumer_cortex_m4f PROPERTIES FIXTURES_REQUIRED flightsim_installed
                       LABELS packaging TIMEOUT 600)
else()
  message(STATUS "arm-none-eabi toolchain not found: the Cortex-M4F consumer test is not registered")
endif()
set_tests_properties(packaging.install_and_move_prefix packaging.add_subdirectory_consumer
  packaging.find_package_consumer PROPERTIES LABELS packaging TIMEOUT 600)
