# flightsim_generate_solver(<target> CONFIG <file.json> [NAME <header>] [NAMESPACE <ns>]
#                           [SCALAR template|float|double] [PARAMETERIZED] [TRIG auto|inline|std]
#                           [SCHEDULE latency|size] [FUNCTIONS <name>...])
#
# Generates a solver from your own parameter file at build time and exposes it as the INTERFACE
# target <target> (include "<header>.hpp"; depends on Eigen only). It is regenerated when the
# parameter file, the templates or the generator change. NAME defaults to <target>, NAMESPACE to
# flightsim::gen_custom, SCALAR to template (functions templated on T); PARAMETERIZED keeps the
# parameters a runtime Params<T> input whose defaults come from the file. TRIG (flightsim-codegen --trig):
# inline (default) computes sin and cos with the header's branch-free kernel for every scalar type,
# auto with the standard library for float and double and the kernel for SIMD packets (faster for
# scalar calls), std with std::sin / std::cos only. SCHEDULE (flightsim-codegen --schedule): latency
# (default) starts each long function's longest chains first (and measured smaller on a Cortex-M4F
# too), size orders statements depth first (fewer values live at once). FUNCTIONS (flightsim-codegen --functions) emits only
# the functions named and those they call; it also names the on-request workspace scan kernels.
#
# Works from any directory of a project that has the targets flightsim::flightsim-codegen and
# flightsim::eigen, whether from add_subdirectory() of this repository or from find_package(flightsim):
# everything it needs is read from those targets, never from a variable of the scope it was defined in.

# The templates flightsim-codegen reads (its C++ side: load_templates in generator/codegen/output.cpp).
set(FLIGHTSIM_TEMPLATE_NAMES header.h.tmpl function.h.tmpl struct.h.tmpl sin_cos.h.tmpl sin_cos_scalar.h.tmpl
    sin_cos_lanes.h.tmpl)

# Records on the generator target where its templates are (FLIGHTSIM_TEMPLATE_DIR) and which files
# they are (FLIGHTSIM_TEMPLATE_FILES), so that generation rules from any scope name and depend on them.
function(flightsim_set_templates generator directory)
  list(TRANSFORM FLIGHTSIM_TEMPLATE_NAMES PREPEND "${directory}/" OUTPUT_VARIABLE files)
  set_target_properties(${generator} PROPERTIES FLIGHTSIM_TEMPLATE_DIR "${directory}" FLIGHTSIM_TEMPLATE_FILES "${files}")
endfunction()

function(flightsim_generate_solver target)
  cmake_parse_arguments(ARG "PARAMETERIZED" "CONFIG;NAME;NAMESPACE;SCALAR;TRIG;SCHEDULE" "FUNCTIONS" ${ARGN})
  if(NOT ARG_CONFIG)
    message(FATAL_ERROR "flightsim_generate_solver(${target}): CONFIG <parameter file> is required")
  endif()
  foreach(needed flightsim::flightsim-codegen flightsim::eigen)
    if(NOT TARGET ${needed})
      message(FATAL_ERROR "flightsim_generate_solver(${target}): target ${needed} not found; call "
                          "find_package(flightsim) or add_subdirectory(<flightsim-codegen>) first")
    endif()
  endforeach()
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
  if(ARG_TRIG)
    list(APPEND extra --trig ${ARG_TRIG})
  endif()
  if(ARG_SCHEDULE)
    list(APPEND extra --schedule ${ARG_SCHEDULE})
  endif()
  if(ARG_FUNCTIONS)
    list(JOIN ARG_FUNCTIONS "," functions)
    list(APPEND extra --functions ${functions})
  endif()
  get_target_property(templates flightsim::flightsim-codegen FLIGHTSIM_TEMPLATE_FILES)
  get_target_property(templates_dir flightsim::flightsim-codegen FLIGHTSIM_TEMPLATE_DIR)
  if(NOT templates OR NOT templates_dir)
    message(FATAL_ERROR "flightsim_generate_solver(${target}): flightsim::flightsim-codegen does not say "
                        "where its templates are (FLIGHTSIM_TEMPLATE_DIR, FLIGHTSIM_TEMPLATE_FILES)")
  endif()
  # add_custom_command takes real target names (an ALIAS neither runs nor orders the build).
  get_target_property(generator flightsim::flightsim-codegen ALIASED_TARGET)
  if(NOT generator)
    set(generator flightsim::flightsim-codegen)
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_generated)
  # The generator would find them next to its binary too; naming them keeps the rule and its
  # dependencies on the same files whatever the layout (a multi-config generator adds a folder).
  add_custom_command(
    OUTPUT ${dir}/${ARG_NAME}.hpp
    COMMAND ${generator} --config ${config} --name ${ARG_NAME} --namespace ${ARG_NAMESPACE}
            --scalar ${ARG_SCALAR} ${extra} --out ${dir} --templates ${templates_dir}
    # write_if_changed keeps an unchanged file's time stamp; touch it so the rule is satisfied.
    COMMAND ${CMAKE_COMMAND} -E touch ${dir}/${ARG_NAME}.hpp
    DEPENDS ${generator} ${config} ${templates}
    COMMENT "Generating solver ${ARG_NAME}.hpp from ${ARG_CONFIG}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${dir}/${ARG_NAME}.hpp)
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE ${dir})
  target_link_libraries(${target} INTERFACE flightsim::eigen)
  add_dependencies(${target} ${target}_generate)
endfunction()
