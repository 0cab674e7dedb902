# The 3-D viewer's page (README "3-D view"): three.js and src/ bundled by build.mjs (esbuild) into a
# C++ source that defines flightsim::viewer_bundle() (runtime/output/viewer_bundle.h), compiled into
# the library flightsim_viewer_page. The npm packages are installed with `npm ci` from the committed
# package-lock.json into the build tree, never into the source tree. With FLIGHTSIM_VIEWER=OFF the
# library holds the "built without the viewer" definition instead and needs no Node.
set(FLIGHTSIM_VIEWER_NODE_MODULES "" CACHE INTERNAL "node_modules of the viewer's npm ci (empty: no viewer)")
if(NOT FLIGHTSIM_VIEWER)
  add_library(flightsim_viewer_page STATIC ${PROJECT_SOURCE_DIR}/runtime/output/viewer_bundle_absent.cpp)
  target_include_directories(flightsim_viewer_page PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_features(flightsim_viewer_page PRIVATE cxx_std_20)
  return()
endif()

find_program(FLIGHTSIM_NODE node)
find_program(FLIGHTSIM_NPM npm)
if(NOT FLIGHTSIM_NODE OR NOT FLIGHTSIM_NPM)
  message(FATAL_ERROR "flightsim: the 3-D viewer needs node and npm to build its page "
                      "(bash .ci/install-deps installs them), or configure with -DFLIGHTSIM_VIEWER=OFF")
endif()

set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(node_modules ${npm_dir}/node_modules)
set(FLIGHTSIM_VIEWER_NODE_MODULES ${node_modules} CACHE INTERNAL "")
# npm ci writes node_modules/.package-lock.json last: the stamp of a complete install.
# --ignore-scripts: no package may run code at install time (esbuild's binary comes as a dependency).
add_custom_command(
  OUTPUT ${node_modules}/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
          ${npm_dir}
  COMMAND ${FLIGHTSIM_NPM} ci --ignore-scripts --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${npm_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "viewer: npm ci (three.js, esbuild, puppeteer-core at the versions of package-lock.json)"
  VERBATIM)
file(MAKE_DIRECTORY ${npm_dir})

set(page_sources src/page.html src/main.js src/view_data.js src/machine.js src/overlays.js src/colour_scale.js
                 src/force_plot.js src/playback.js build.mjs)
list(TRANSFORM page_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(bundle_source ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
add_custom_command(
  OUTPUT ${bundle_source} ${CMAKE_CURRENT_BINARY_DIR}/view-template.html
  COMMAND ${FLIGHTSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --node-modules ${node_modules}
          --out ${bundle_source} --html ${CMAKE_CURRENT_BINARY_DIR}/view-template.html
  DEPENDS ${page_sources} ${node_modules}/.package-lock.json
  COMMENT "viewer: bundling three.js and the page (esbuild)"
  VERBATIM)
add_library(flightsim_viewer_page STATIC ${bundle_source})
target_include_directories(flightsim_viewer_page PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_features(flightsim_viewer_page PRIVATE cxx_std_20)
