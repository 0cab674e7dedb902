# flightsim_generate_solver(<target> CONFIG <file.json> [NAME <header>] [NAMESPACE <ns>]
#                           [SCALAR template|float|double] [PARAMETERIZED])
#
# Generates a solver from your own parameter file at build time and exposes it as the INTERFACE
# target <target> (include "<header>.hpp"; depends on Eigen only). It is regenerated when the
# parameter file, the templates or the generator change. NAME defaults to <target>, NAMESPACE to
# flightsim::gen_custom, SCALAR to template (functions templated on T); PARAMETERIZED keeps the
# parameters a runtime Params<T> input whose defaults come from the file.
function(flightsim_generate_solver target)
  cmake_parse_arguments(ARG "PARAMETERIZED" "CONFIG;NAME;NAMESPACE;SCALAR" "" ${ARGN})
  if(NOT ARG_CONFIG)
    message(FATAL_ERROR "flightsim_generate_solver(${target}): CONFIG <parameter file> is required")
  endif()
  get_filename_component(config ${ARG_CONFIG} ABSOLUTE)
  if(NOT ARG_NAME)
    set(ARG_NAME ${target})
  endif()
  if(NOT ARG_NAMESPACE)
    set(ARG_NAMESPACE flightsim::gen_custom)
  endif()
  if(NOT ARG_SCALAR)
    set(ARG_SCALAR template)
  endif()
  set(extra)
  if(ARG_PARAMETERIZED)
    set(extra --parameterized)
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_generated)
  add_custom_command(
    OUTPUT ${dir}/${ARG_NAME}.hpp
    COMMAND $<TARGET_FILE:flightsim-codegen> --config ${config} --name ${ARG_NAME} --namespace ${ARG_NAMESPACE}
            --scalar ${ARG_SCALAR} ${extra} --out ${dir} --templates ${FLIGHTSIM_TEMPLATE_DIR}
    DEPENDS flightsim-codegen ${config} ${FLIGHTSIM_TEMPLATE_DIR}/header.h.tmpl
            ${FLIGHTSIM_TEMPLATE_DIR}/function.h.tmpl ${FLIGHTSIM_TEMPLATE_DIR}/struct.h.tmpl
    COMMENT "Generating solver ${ARG_NAME}.hpp from ${ARG_CONFIG}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${dir}/${ARG_NAME}.hpp)
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE ${dir})
  target_link_libraries(${target} INTERFACE Eigen3::Eigen)
  add_dependencies(${target} ${target}_generate)
endfunction()
