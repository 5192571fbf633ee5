# libdexplan_framework and the `dexplan` command line. Each module folder adds its sources to the library (and its
# unit tests, in <module>/test/) in its own CMakeLists.txt.
add_library(dexplan_framework SHARED)
add_library(dexplan::framework ALIAS dexplan_framework)
target_include_directories(dexplan_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/dexplan/framework>)
target_link_libraries(dexplan_framework PUBLIC dexplan::sdk PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(dexplan_framework PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
dexplan_warnings(dexplan_framework)
target_compile_definitions(dexplan_framework PRIVATE DEXPLAN_FRAMEWORK_VERSION="${PROJECT_VERSION}")

add_subdirectory(config)
add_subdirectory(plugin_host)
add_subdirectory(world)
add_subdirectory(modes)
add_subdirectory(motion)
add_subdirectory(search)
add_subdirectory(plan)
add_subdirectory(bench)
add_subdirectory(viewer)

add_executable(dexplan cli/main.cc cli/commands.cc cli/bench_commands.cc)
target_link_libraries(dexplan PRIVATE dexplan_framework CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(dexplan PRIVATE
  DEXPLAN_VERSION="${PROJECT_VERSION}"
  DEXPLAN_SOURCE_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/templates"
  DEXPLAN_INSTALL_TEMPLATES_SUBDIR="${CMAKE_INSTALL_DATADIR}/dexplan/templates")
dexplan_warnings(dexplan)

install(TARGETS dexplan_framework dexplan
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
