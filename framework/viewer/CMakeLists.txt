# framework/viewer (DEXPLAN_BUILD_VIEWER): the plan viewer. The page's script (src/, npm packages pinned in
# package-lock.json, installed by setup.sh) is bundled by esbuild into one file at build time and compiled into the
# library as a string.
find_program(DEXPLAN_NODE node)
if(NOT DEXPLAN_NODE)
  message(FATAL_ERROR "dexplan's plan viewer is bundled with Node.js, which was not found: run ./setup.sh (it installs "
                      "Node and the viewer's npm packages), install nodejs and run 'npm ci' in framework/viewer, or "
                      "configure with -DDEXPLAN_BUILD_VIEWER=OFF to build without the viewer (no plan.html)")
endif()
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild)
  message(FATAL_ERROR "the viewer's npm packages are not installed: run ./setup.sh, or 'npm ci' in "
                      "${CMAKE_CURRENT_SOURCE_DIR}, or configure with -DDEXPLAN_BUILD_VIEWER=OFF to build without "
                      "the viewer (no plan.html)")
endif()
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
set(bundle_js ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.js)
set(bundle_cc ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cc)
add_custom_command(OUTPUT ${bundle_js}
  COMMAND ${DEXPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --out ${bundle_js}
  DEPENDS ${viewer_sources} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Bundling the plan viewer's script")
add_custom_command(OUTPUT ${bundle_cc}
  COMMAND ${CMAKE_COMMAND} -DIN=${bundle_js} -DOUT=${bundle_cc} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_bundle.cmake
  DEPENDS ${bundle_js} ${CMAKE_CURRENT_SOURCE_DIR}/embed_bundle.cmake
  COMMENT "Embedding the plan viewer's script")
dexplan_module(viewer SOURCES view.cc ${bundle_cc}
  DEPENDS dexplan_plan dexplan_world
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
if(DEXPLAN_BUILD_TESTS)
  dexplan_module_tests(viewer dexplan_viewer_tests SOURCES test/view_test.cc LINK nlohmann_json::nlohmann_json)
endif()
