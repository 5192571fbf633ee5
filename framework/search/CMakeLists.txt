# framework/search: the feasibility checks over the plugins, the RRT, Level 1 and Level 2, the search's options
# and plan extraction.
dexplan_module(search SOURCES checks.cc rrt.cc level1.cc level2.cc planner.cc options.cc build_plan.cc
  DEPENDS dexplan_plan dexplan_motion
  PRIVATE_DEPENDS dexplan_modes)
if(DEXPLAN_BUILD_TESTS)
  file(GLOB search_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cc)
  dexplan_module_tests(search dexplan_search_tests SOURCES ${search_test_sources})
endif()
