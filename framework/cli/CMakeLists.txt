# The `dexplan` command line, on top of every module.
add_executable(dexplan main.cc arguments.cc commands.cc bench_commands.cc urdf_hand_task.cc)
target_link_libraries(dexplan PRIVATE dexplan_framework CLI11::CLI11)
target_compile_definitions(dexplan PRIVATE
  DEXPLAN_VERSION="${PROJECT_VERSION}"
  DEXPLAN_INSTALL_TEMPLATES_SUBDIR="${CMAKE_INSTALL_DATADIR}/dexplan/templates")
if(TARGET dexplan_viewer)
  target_compile_definitions(dexplan PRIVATE DEXPLAN_HAVE_VIEWER=1)
endif()
dexplan_warnings(dexplan)
install(TARGETS dexplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
