# Examples built with dexplan (so that a change that breaks them fails the build) and run by the tests.
add_subdirectory(cpp_api)
dexplan_warnings(plan_a_task)
if(DEXPLAN_BUILD_TESTS AND DEXPLAN_BUILD_PLUGINS)
  add_test(NAME examples.plan_a_task COMMAND plan_a_task ${PROJECT_SOURCE_DIR}/configs/pushing.yaml)
  set_tests_properties(examples.plan_a_task PROPERTIES PASS_REGULAR_EXPRESSION "ok: [0-9]+ steps verified")
endif()

# The GNU parallel example on its tiny suite: the merged report must count all four runs as found.
if(DEXPLAN_BUILD_TESTS AND DEXPLAN_BUILD_PLUGINS)
  add_test(NAME examples.batch_run_parallel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch/run-parallel.sh ${CMAKE_CURRENT_SOURCE_DIR}/batch/tiny-suite.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/batch-example 2)
  set_tests_properties(examples.batch_run_parallel PROPERTIES
    ENVIRONMENT "DEXPLAN=$<TARGET_FILE:dexplan>"
    PASS_REGULAR_EXPRESSION "\\| all \\| 4 \\| 100\\.0 % \\(4/4\\)" TIMEOUT 300)
endif()
# The Python examples (framework/python's module): plot a plan, and a batch of 20 random in-hand goals.
if(DEXPLAN_BUILD_TESTS AND DEXPLAN_BUILD_PLUGINS AND TARGET dexplan_python)
  set(python_env "PYTHONPATH=${DEXPLAN_PYTHON_BUILD_DIR};DEXPLAN_THREADS=1")
  add_test(NAME examples.python_plan_and_plot
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/plan_and_plot.py
                   ${PROJECT_SOURCE_DIR}/configs/pushing.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/python-plot)
  set_tests_properties(examples.python_plan_and_plot PROPERTIES ENVIRONMENT "${python_env}"
    PASS_REGULAR_EXPRESSION "verified: ok: [0-9]+ steps verified.*written .*path.png, .*forces.png, .*plan.json")
  add_test(NAME examples.python_inhand_batch
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/inhand_batch.py --count 20 --time-budget 2)
  set_tests_properties(examples.python_inhand_batch PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 300
    PASS_REGULAR_EXPRESSION "\\| 20 \\| [0-9]+ \\|.*success: [1-9][0-9]*/20")
endif()
if(DEXPLAN_BUILD_TESTS)
  dexplan_label_directory_tests(e2e)
endif()
