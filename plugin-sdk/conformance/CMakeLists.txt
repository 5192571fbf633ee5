# dexplan-plugin-check: the conformance checker every plugin author runs on their library. It reads --config files
# with yaml-cpp itself (the SDK library has no YAML; plugins never see it).
add_executable(dexplan_plugin_check plugin_check_main.cc tier_support.cc tiers.cc mechanics_cases.cc robot_probes.cc
  robot_tier.cc task_tier.cc optimizer_tier.cc threads_tier.cc isolation.cc config_file.cc)
set_target_properties(dexplan_plugin_check PROPERTIES OUTPUT_NAME dexplan-plugin-check EXPORT_NAME plugin_check)
find_package(Threads REQUIRED)
target_link_libraries(dexplan_plugin_check PRIVATE dexplan::sdk GTest::gtest yaml-cpp Threads::Threads)
# Messages name their source file (GoogleTest's "file:line: Failure", "Skipped"): relative to the source tree, so
# that an installed checker prints no path of the machine it was built on.
target_compile_options(dexplan_plugin_check PRIVATE -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
dexplan_warnings(dexplan_plugin_check)
install(TARGETS dexplan_plugin_check EXPORT dexplan_sdkTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
