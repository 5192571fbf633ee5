# libdexplan_framework (plugin host, task files, and from later modules the world, modes, motion, search and
# plan) and the `dexplan` command line.
add_library(dexplan_framework SHARED
  config/config_reader.cc
  config/task_file.cc
  config/yaml_config.cc
  plugin_host/plugin_host.cc
  plugin_host/task_plugins.cc
)
add_library(dexplan::framework ALIAS dexplan_framework)
target_include_directories(dexplan_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dexplan/framework>)
target_link_libraries(dexplan_framework
  PUBLIC dexplan::sdk
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(dexplan_framework PRIVATE
  DEXPLAN_BUILD_PLUGIN_DIR="${DEXPLAN_PLUGIN_OUTPUT_DIRECTORY}"
  DEXPLAN_BUILD_BINARY_DIR="${PROJECT_BINARY_DIR}")
set_target_properties(dexplan_framework PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
dexplan_warnings(dexplan_framework)

add_executable(dexplan cli/main.cc cli/commands.cc)
target_link_libraries(dexplan PRIVATE dexplan_framework CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(dexplan PRIVATE
  DEXPLAN_VERSION="${PROJECT_VERSION}"
  DEXPLAN_SOURCE_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/templates"
  DEXPLAN_INSTALL_TEMPLATES_SUBDIR="${CMAKE_INSTALL_DATADIR}/dexplan/templates")
dexplan_warnings(dexplan)

install(TARGETS dexplan_framework dexplan
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(DEXPLAN_BUILD_TESTS)
  add_subdirectory(config/test)
endif()
