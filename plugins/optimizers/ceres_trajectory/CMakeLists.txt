# ceres_trajectory: the Level-3 trajectory optimiser (docs/optimizer.md). Its stages are a static library of their
# own (ceres_trajectory_core), which the plugin and the known-answer tests link.
add_library(ceres_trajectory_core STATIC smoothing.cc forces.cc time_scaling.cc validation.cc ceres_solve.cc)
set_target_properties(ceres_trajectory_core PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                       VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(ceres_trajectory_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ceres_trajectory_core PUBLIC dexplan::sdk PRIVATE Ceres::ceres)
dexplan_warnings(ceres_trajectory_core)

dexplan_add_plugin(optimizer_ceres_trajectory KIND optimizer SOURCES ceres_trajectory.cc PLUGINS ceres_trajectory
                   LINK_LIBRARIES ceres_trajectory_core)
dexplan_warnings(optimizer_ceres_trajectory)

if(DEXPLAN_BUILD_TESTS)
  dexplan_conformance_test(optimizer_ceres_trajectory optimizer_ceres_trajectory --kind optimizer)
  add_executable(dexplan_ceres_trajectory_tests test/trajectory_test.cc)
  target_link_libraries(dexplan_ceres_trajectory_tests PRIVATE ceres_trajectory_core GTest::gtest GTest::gtest_main)
  dexplan_warnings(dexplan_ceres_trajectory_tests)
  gtest_discover_tests(dexplan_ceres_trajectory_tests TEST_PREFIX "ceres_trajectory." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit)
endif()
