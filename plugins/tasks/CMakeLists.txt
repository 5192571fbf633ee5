# The task designs. Both share common/logistic_task.cc, compiled into each library.
foreach(id extrinsic_dexterity inhand)
  dexplan_add_plugin(task_${id} KIND task SOURCES ${id}/${id}.cc common/logistic_task.cc PLUGINS ${id})
  dexplan_warnings(task_${id})
  if(DEXPLAN_BUILD_TESTS)
    dexplan_conformance_test(task_${id} task_${id} --kind task)
  endif()
endforeach()
if(DEXPLAN_BUILD_TESTS)
  add_executable(dexplan_task_plugin_tests test/task_plugins_test.cc)
  target_link_libraries(dexplan_task_plugin_tests PRIVATE dexplan::sdk GTest::gtest GTest::gtest_main)
  target_compile_definitions(dexplan_task_plugin_tests PRIVATE
    EXTRINSIC_DEXTERITY_LIBRARY="$<TARGET_FILE:task_extrinsic_dexterity>"
    INHAND_LIBRARY="$<TARGET_FILE:task_inhand>")
  add_dependencies(dexplan_task_plugin_tests task_extrinsic_dexterity task_inhand)
  dexplan_warnings(dexplan_task_plugin_tests)
  gtest_discover_tests(dexplan_task_plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()
