# Cross-module tests: the plugin host against real good and bad plugin libraries, the command line, the
# conformance checker, and the SDK exported and used out of tree.
set(DEXPLAN_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
set(DEXPLAN_BAD_PLUGIN_DIR ${DEXPLAN_TEST_PLUGIN_DIR}/bad)
set(DEXPLAN_GOOD_PLUGIN_DIR ${DEXPLAN_TEST_PLUGIN_DIR}/good)

add_subdirectory(bad_plugins)
add_subdirectory(layering)

# Good plugins: every template, instantiated in the build tree as `template_<kind>`.
set(good_targets "")
foreach(kind robot mechanics task optimizer)
  set(NAME template_${kind})
  string(SUBSTRING ${kind} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${kind} 1 -1 rest)
  set(CLASS Template${first}${rest})
  configure_file(${PROJECT_SOURCE_DIR}/templates/${kind}/plugin.cc ${CMAKE_CURRENT_BINARY_DIR}/templates/${NAME}.cc @ONLY)
  dexplan_add_plugin(test_${NAME} KIND ${kind} SOURCES ${CMAKE_CURRENT_BINARY_DIR}/templates/${NAME}.cc
                     PLUGINS ${NAME} OUTPUT_DIRECTORY ${DEXPLAN_GOOD_PLUGIN_DIR} NO_INSTALL)
  dexplan_warnings(test_${NAME})
  list(APPEND good_targets test_${NAME})
  # The conformance checker passes every template as it is.
  dexplan_conformance_test(template_${kind} test_${NAME} --kind ${kind})
endforeach()

# The checker fails a plugin that lets a foreign exception escape, and says why.
add_test(NAME conformance.rejects_foreign_exceptions
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/throws_foreign/libbad_throws_foreign.so)
set_tests_properties(conformance.rejects_foreign_exceptions PROPERTIES WILL_FAIL TRUE)
add_test(NAME conformance.names_the_foreign_exception
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/throws_foreign/libbad_throws_foreign.so
                 --gtest_filter=*ConfiguresWithDefaults*)
set_tests_properties(conformance.names_the_foreign_exception PROPERTIES
  PASS_REGULAR_EXPRESSION "a non-dexplan exception escaped the plugin: robot 'throws_foreign' threw std::invalid_argument from DoConfigure: cannot open calibration file ''")
# ... and reports a library it cannot load as a failed handshake.
add_test(NAME conformance.reports_load_failures
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/no_entry_point/libbad_no_entry_point.so)
set_tests_properties(conformance.reports_load_failures PROPERTIES WILL_FAIL TRUE)

add_executable(dexplan_cross_tests plugin_host_test.cc cli_test.cc)
target_link_libraries(dexplan_cross_tests PRIVATE dexplan_framework GTest::gtest GTest::gtest_main)
target_compile_definitions(dexplan_cross_tests PRIVATE
  DEXPLAN_GOOD_PLUGIN_DIR="${DEXPLAN_GOOD_PLUGIN_DIR}"
  DEXPLAN_BAD_PLUGIN_DIR="${DEXPLAN_BAD_PLUGIN_DIR}"
  DEXPLAN_EXE="$<TARGET_FILE:dexplan>")
add_dependencies(dexplan_cross_tests dexplan dexplan_bad_plugins ${good_targets})
# new-plugin --urdf's task file is checked with a dry run, which loads the plugins it names.
if(TARGET robot_urdf_hand AND TARGET mechanics_quasistatic AND TARGET task_inhand)
  target_compile_definitions(dexplan_cross_tests PRIVATE DEXPLAN_URDF_HAND_TASKS=1
                                                         DEXPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(dexplan_cross_tests robot_urdf_hand mechanics_quasistatic task_inhand)
endif()
dexplan_warnings(dexplan_cross_tests)
gtest_discover_tests(dexplan_cross_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)
# Damaged and junk plugin files, crashing and hanging plugins, and the checker's usage, --config and task tier.
include(${CMAKE_CURRENT_SOURCE_DIR}/plugin_robustness.cmake)

# The SDK installed into a temporary prefix; every template instantiated out of tree, built against it, checked
# with the installed dexplan-plugin-check, and loaded by name from a task file by the installed dexplan.
add_test(NAME sdk_export.templates_build_and_load_out_of_tree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_export/run.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sdk_export
                 "${CMAKE_CXX_FLAGS}" "${CMAKE_MODULE_LINKER_FLAGS}"
                 "$<$<TARGET_EXISTS:dexplan_python>:${Python3_EXECUTABLE}>")
set_tests_properties(sdk_export.templates_build_and_load_out_of_tree PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
                     LABELS "e2e;slow")

# The mechanics tier fails a mechanics plugin that finds everything feasible while claiming to check forces, and
# names the case and the reason.
add_test(NAME conformance.rejects_unsound_mechanics
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/unsound_mechanics/libbad_unsound_mechanics.so --kind mechanics)
set_tests_properties(conformance.rejects_unsound_mechanics PROPERTIES WILL_FAIL TRUE)
add_test(NAME conformance.names_the_unsound_mechanics_case
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/unsound_mechanics/libbad_unsound_mechanics.so
                 --gtest_filter=Mechanics/*.Case_no_contacts_at_rest)
set_tests_properties(conformance.names_the_unsound_mechanics_case PROPERTIES
  PASS_REGULAR_EXPRESSION "case 'no_contacts_at_rest' \\(a free cube under gravity, at rest, with no contacts at all\\), CheckStep: a model that checks forces \\(Capabilities::checks_forces\\) must find it infeasible, but it was found feasible")

# The optimizer tier fails an optimiser whose results penetrate the environment, and names the step and the depth.
add_test(NAME conformance.rejects_a_penetrating_optimizer
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/penetrating_optimizer/libbad_penetrating_optimizer.so
                 --kind optimizer)
set_tests_properties(conformance.rejects_a_penetrating_optimizer PROPERTIES WILL_FAIL TRUE)
add_test(NAME conformance.names_the_penetrating_step
         COMMAND dexplan_plugin_check ${DEXPLAN_BAD_PLUGIN_DIR}/penetrating_optimizer/libbad_penetrating_optimizer.so
                 --gtest_filter=Optimizer/*.Problem_a_push)
set_tests_properties(conformance.names_the_penetrating_step PROPERTIES
  PASS_REGULAR_EXPRESSION "a push, step 1: the object penetrates the environment by 0\\.2")

# The threads tier fails a task whose relocation weights take turns through a static counter that all its
# instances share (the task tier alone passes it), and names the call and both answers. Under ThreadSanitizer the
# same counter is a data race, which its report names and which fails the check.
set(round_robin_task ${DEXPLAN_BAD_PLUGIN_DIR}/unsound_task/libbad_unsound_task.so --plugin round_robin_task)
add_test(NAME conformance.accepts_a_round_robin_task_in_its_task_tier
         COMMAND dexplan_plugin_check ${round_robin_task} --gtest_filter=Task/*)
add_test(NAME conformance.rejects_state_shared_between_instances COMMAND dexplan_plugin_check ${round_robin_task})
set_tests_properties(conformance.rejects_state_shared_between_instances PROPERTIES WILL_FAIL TRUE)
if(NOT DEXPLAN_TSAN)
  add_test(NAME conformance.names_the_call_whose_answers_differ_between_instances
           COMMAND dexplan_plugin_check ${round_robin_task} --gtest_filter=Threads/*)
  set_tests_properties(conformance.names_the_call_whose_answers_differ_between_instances PROPERTIES
    PASS_REGULAR_EXPRESSION "4 instances running at once, each on a thread of its own, answer as one instance alone: RelocationTimestepWeights\\([0-9]+, [0-9]+\\): instance [1-4] of 4, round [1-3] of 3, with the other instances running at once on threads of their own, answered \\[[0-9, ]+\\]; instance 1 alone answered \\[[0-9, ]+\\]")
else()
  add_test(NAME conformance.tsan_reports_state_shared_between_instances
           COMMAND dexplan_plugin_check ${round_robin_task} --gtest_filter=Threads/*)
  set_tests_properties(conformance.tsan_reports_state_shared_between_instances PROPERTIES LABELS parallel
    ENVIRONMENT "TSAN_OPTIONS=${DEXPLAN_TSAN_OPTIONS}"
    PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race.*was ended by ThreadSanitizer \\(exit status 66\\) at its report above in Threads/round_robin_task\\.ConcurrentInstancesAgree")
  set_property(GLOBAL APPEND PROPERTY DEXPLAN_PARALLEL_TEST_TARGETS bad_unsound_task)
endif()

# The robot tier passes a correct planar arm, fails the same arm with forward kinematics that do not invert its
# inverse kinematics, with a ReachableSurfacePoints that ignores the object pose, with a contact sampler that
# keeps state between calls and with visual geometry whose elements change with the joints, and names the broken
# checks.
set(inconsistent_robot ${DEXPLAN_BAD_PLUGIN_DIR}/inconsistent_robot/libbad_inconsistent_robot.so)
add_test(NAME conformance.accepts_planar_arm
         COMMAND dexplan_plugin_check ${inconsistent_robot} --kind robot --gtest_filter=*/planar_arm.*)
set_tests_properties(conformance.accepts_planar_arm PROPERTIES
  PASS_REGULAR_EXPRESSION "9 tests from Robot/planar_arm \\(" FAIL_REGULAR_EXPRESSION "FAILED|SKIPPED")
add_test(NAME conformance.rejects_inconsistent_robot COMMAND dexplan_plugin_check ${inconsistent_robot} --kind robot)
set_tests_properties(conformance.rejects_inconsistent_robot PROPERTIES WILL_FAIL TRUE)
foreach(id arm_wrong_fk arm_wrong_reach arm_stateful_sampler arm_shifting_visuals)
  add_test(NAME conformance.rejects_${id}
           COMMAND dexplan_plugin_check ${inconsistent_robot} --kind robot --gtest_filter=*/${id}.*)
  set_tests_properties(conformance.rejects_${id} PROPERTIES WILL_FAIL TRUE)
endforeach()
add_test(NAME conformance.names_the_inconsistent_forward_kinematics
         COMMAND dexplan_plugin_check ${inconsistent_robot}
                 --gtest_filter=Robot/arm_wrong_fk.InverseKinematicsMatchesForwardKinematics)
set_tests_properties(conformance.names_the_inconsistent_forward_kinematics PROPERTIES
  PASS_REGULAR_EXPRESSION "ForwardKinematics\\(InverseKinematics\\(contact\\)\\) puts the fingertip on the contact: finger 0 on candidate [0-9]+ \\(world \\([^)]*\\)\\) at the identity object pose: ForwardKinematics\\(\\[[^)]*\\]\\)\\[0\\] = \\([^)]*\\) is [0-9.e+-]+ from the contact's world position")
add_test(NAME conformance.names_the_inconsistent_reachable_points
         COMMAND dexplan_plugin_check ${inconsistent_robot}
                 --gtest_filter=Robot/arm_wrong_reach.RejectsUnreachableContacts)
set_tests_properties(conformance.names_the_inconsistent_reachable_points PROPERTIES
  PASS_REGULAR_EXPRESSION "IsReachable rejects what ReachableSurfacePoints does not list: finger 0 on candidate [0-9]+ \\(world \\([^)]*\\)\\) at object pose \\[[^)]*\\]: not listed by ReachableSurfacePoints, but IsReachable is true")
add_test(NAME conformance.names_the_stateful_sampler
         COMMAND dexplan_plugin_check ${inconsistent_robot} --gtest_filter=Robot/arm_stateful_sampler.SameInputsSameResults)
set_tests_properties(conformance.names_the_stateful_sampler PROPERTIES
  PASS_REGULAR_EXPRESSION "SampleContacts with generators of the same seed gives the same contacts: SampleContacts at the identity object pose from [0-9]+ candidates, current \\[-\\], seed 1: first \\[")
add_test(NAME conformance.names_the_shifting_visual_geometry
         COMMAND dexplan_plugin_check ${inconsistent_robot} --gtest_filter=Robot/arm_shifting_visuals.DrawsItsVisualGeometry)
set_tests_properties(conformance.names_the_shifting_visual_geometry PROPERTIES
  PASS_REGULAR_EXPRESSION "VisualGeometry gives [23] elements, [^\n]* gave [23] \\(or other links in another order\\); give the same elements for any joints")

# End to end: every task file in configs/ planned by the dexplan binary with the shipped plugins and the plan
# verified again by `dexplan verify`; an unreachable goal ends within its budget; a seed reproduces its plan.
if(DEXPLAN_BUILD_PLUGINS)
  add_executable(dexplan_plan_verify_tests plan_verify_test.cc tolerances_test.cc)
  target_link_libraries(dexplan_plan_verify_tests PRIVATE dexplan_framework nlohmann_json::nlohmann_json GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(dexplan_plan_verify_tests PRIVATE DEXPLAN_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(dexplan_plan_verify_tests robot_free_spheres mechanics_quasidynamic mechanics_quasistatic task_extrinsic_dexterity
                   task_inhand)
  dexplan_warnings(dexplan_plan_verify_tests)
  gtest_discover_tests(dexplan_plan_verify_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e)

  add_executable(dexplan_end_to_end_tests end_to_end_test.cc)
  target_link_libraries(dexplan_end_to_end_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(dexplan_end_to_end_tests PRIVATE
    DEXPLAN_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
    DEXPLAN_SHARED_DIR="${DEXPLAN_SHARED_DIR}"
    DEXPLAN_EXE="$<TARGET_FILE:dexplan>"
    DEXPLAN_HAVE_VIEWER=$<BOOL:${DEXPLAN_BUILD_VIEWER}>)
  add_dependencies(dexplan_end_to_end_tests dexplan robot_free_spheres mechanics_quasistatic mechanics_quasidynamic
                   mechanics_force_closure task_extrinsic_dexterity task_inhand)
  dexplan_warnings(dexplan_end_to_end_tests)
  # (TIMEOUT: the slide and pick plans in about 155 s under ASan; the others within seconds.)
  gtest_discover_tests(dexplan_end_to_end_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS e2e TIMEOUT 1000)

  # The parallel search (--threads) on task files using every shipped robot, mechanics and task plugin: the same
  # seed and threads give the same plan, which verifies. Label parallel: the tsan preset runs these.
  add_executable(dexplan_parallel_tests parallel_test.cc)
  target_link_libraries(dexplan_parallel_tests PRIVATE dexplan_framework nlohmann_json::nlohmann_json GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(dexplan_parallel_tests PRIVATE DEXPLAN_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(dexplan_parallel_tests robot_free_spheres robot_ddhand robot_delta_array robot_urdf_hand
                   mechanics_quasidynamic mechanics_quasistatic mechanics_force_closure task_extrinsic_dexterity
                   task_inhand)
  dexplan_warnings(dexplan_parallel_tests)
  gtest_discover_tests(dexplan_parallel_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS parallel TIMEOUT 900)

  # dexplan bench and batch through the binary: worker isolation (a crash, a hang), resuming, and a manifest spread
  # over GNU parallel merging into the same results as one process.
  add_executable(dexplan_batch_tests batch_test.cc)
  target_link_libraries(dexplan_batch_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(dexplan_batch_tests PRIVATE
    DEXPLAN_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
    DEXPLAN_BAD_PLUGIN_DIR="${DEXPLAN_BAD_PLUGIN_DIR}"
    DEXPLAN_EXE="$<TARGET_FILE:dexplan>")
  add_dependencies(dexplan_batch_tests dexplan dexplan_bad_plugins robot_free_spheres mechanics_quasistatic
                   mechanics_quasidynamic task_extrinsic_dexterity task_inhand)
  dexplan_warnings(dexplan_batch_tests)
  gtest_discover_tests(dexplan_batch_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 300)

  # The plan viewer in Debian's chromium, headless (skipped, saying why, without chromium). Its screenshot of the
  # last step is the one in the README (docs/images/viewer.png).
  if(DEXPLAN_BUILD_VIEWER)
  add_test(NAME viewer.browser
           COMMAND ${DEXPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.mjs $<TARGET_FILE:dexplan>
                   ${PROJECT_SOURCE_DIR}/configs/pick_card.yaml ${CMAKE_CURRENT_BINARY_DIR}/viewer-test
                   ${CMAKE_CURRENT_BINARY_DIR}/viewer-test.png)
  set_tests_properties(viewer.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "e2e;browser")
  # The robot drawn: a DDHand plan and a 64-robot delta-array plan, their links on screen, the camera and legend.
  add_test(NAME viewer.browser_robots
           COMMAND ${DEXPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/robots_browser_test.mjs $<TARGET_FILE:dexplan>
                   ${PROJECT_SOURCE_DIR}/configs/ddhand_push_reorient.yaml
                   ${CMAKE_CURRENT_SOURCE_DIR}/viewer/delta_array_64.yaml ${CMAKE_CURRENT_BINARY_DIR}/viewer-robots-test)
  set_tests_properties(viewer.browser_robots PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS "e2e;browser")
  # A timed plan (Level 3): the plots run against time.
  add_test(NAME viewer.browser_timed
           COMMAND ${DEXPLAN_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/timed_browser_test.mjs $<TARGET_FILE:dexplan>
                   ${PROJECT_SOURCE_DIR}/configs/delta_planar_reorient.yaml ${CMAKE_CURRENT_BINARY_DIR}/viewer-timed-test)
  set_tests_properties(viewer.browser_timed PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "e2e;browser")
  endif()
endif()

# The conformance checker's own tests above (conformance.*) are unit tests; the others have their labels.
dexplan_label_directory_tests(unit)

# The fuzz targets' replays over their corpora and regressions, and the malformed-input corpus (README.md in each).
add_subdirectory(fuzz)
add_subdirectory(malformed)
add_subdirectory(soak)
