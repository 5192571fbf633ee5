target_sources(dexplan_framework PRIVATE plugin_host.cc task_plugins.cc)
target_link_libraries(dexplan_framework PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(dexplan_framework PRIVATE
  DEXPLAN_BUILD_PLUGIN_DIR="${DEXPLAN_PLUGIN_OUTPUT_DIRECTORY}"
  DEXPLAN_BUILD_LIBRARY_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
