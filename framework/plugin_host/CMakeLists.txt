# framework/plugin_host: search paths, plugin index files, resolving ids to libraries, creating plugins.
dexplan_module(plugin_host SOURCES plugin_host.cc
  DEPENDS dexplan::sdk
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(dexplan_plugin_host PRIVATE
  DEXPLAN_BUILD_PLUGIN_DIR="${DEXPLAN_PLUGIN_OUTPUT_DIRECTORY}"
  DEXPLAN_BUILD_LIBRARY_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
