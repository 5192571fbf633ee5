# framework/search: the feasibility checks over the plugins, the RRT, Level 1 and Level 2, the search's options
# and plan extraction.
dexplan_module(search SOURCES checks.cc rrt.cc level1.cc level2.cc planner.cc options.cc build_plan.cc
  DEPENDS dexplan_plan dexplan_motion
  PRIVATE_DEPENDS dexplan_modes)
if(DEXPLAN_BUILD_TESTS)
  file(GLOB search_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cc)
  # The tests use contact modes (a step's mode, as the search derives it), a real world, and the shipped robot,
  # mechanics and task plugins, loaded from the build tree's plugin folder through the plugin host.
  dexplan_module_tests(search dexplan_search_tests SOURCES ${search_test_sources}
    LINK dexplan_modes dexplan_world dexplan_plugin_host)
  if(DEXPLAN_BUILD_PLUGINS)
    target_compile_definitions(dexplan_search_tests PRIVATE
      DEXPLAN_BUILD_PLUGIN_DIR="${DEXPLAN_PLUGIN_OUTPUT_DIRECTORY}")
    add_dependencies(dexplan_search_tests robot_free_spheres mechanics_quasistatic task_extrinsic_dexterity)
  endif()
endif()
