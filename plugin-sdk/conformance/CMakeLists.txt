# dexplan-plugin-check: the conformance checker every plugin author runs on their library.
add_executable(dexplan_plugin_check plugin_check_main.cc tier_support.cc tiers.cc mechanics_cases.cc robot_probes.cc
  robot_tier.cc)
set_target_properties(dexplan_plugin_check PROPERTIES OUTPUT_NAME dexplan-plugin-check EXPORT_NAME plugin_check)
target_link_libraries(dexplan_plugin_check PRIVATE dexplan::sdk GTest::gtest)
dexplan_warnings(dexplan_plugin_check)
install(TARGETS dexplan_plugin_check EXPORT dexplan_sdkTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
