# Plugin files that are not what they claim (truncated, text, unrelated libraries) and plugins that crash or hang:
# the host skips or refuses them by name, and the conformance checker reports them without dying itself. Also the
# checker's own usage: --help, --config FILE and the task tier. Included from tests/CMakeLists.txt.
target_sources(dexplan_cross_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/plugin_files_test.cc)

# checker_test(<name> STATUS <n> [TRUNCATE ...] [EXPECT <regex>]... [REJECT <regex>]... ARGS <checker arguments>...)
function(checker_test name)
  cmake_parse_arguments(ARG "" "STATUS" "TRUNCATE;EXPECT;REJECT;ARGS" ${ARGN})
  set(checks STATUS ${ARG_STATUS})
  if(ARG_TRUNCATE)
    list(APPEND checks TRUNCATE ${ARG_TRUNCATE})
  endif()
  foreach(re IN LISTS ARG_EXPECT)
    list(APPEND checks EXPECT "${re}")
  endforeach()
  foreach(re IN LISTS ARG_REJECT)
    list(APPEND checks REJECT "${re}")
  endforeach()
  add_test(NAME conformance.${name}
           COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_LIST_DIR}/expect_output.cmake -- ${checks}
                   RUN $<TARGET_FILE:dexplan_plugin_check> ${ARG_ARGS})
  # A checker that hangs with its plugin (no process per check) fails here rather than at ctest's default.
  set_tests_properties(conformance.${name} PROPERTIES TIMEOUT 120)
endfunction()

set(template_robot ${DEXPLAN_GOOD_PLUGIN_DIR}/libtest_template_robot.so)
set(crashing ${DEXPLAN_BAD_PLUGIN_DIR}/crashing_mechanics/libbad_crashing_mechanics.so)
set(unsound_task ${DEXPLAN_BAD_PLUGIN_DIR}/unsound_task/libbad_unsound_task.so)
set(configs ${CMAKE_CURRENT_LIST_DIR}/checker_configs)
set(damaged ${CMAKE_CURRENT_BINARY_DIR}/damaged_plugins)

# A truncated copy of a real plugin (its first half, its first 1000 bytes) is refused by name, before dlopen would
# map it past its end (SIGBUS): a plugin error, exit 3, as in dexplan.
if(TARGET robot_free_spheres)
  set(intact $<TARGET_FILE:robot_free_spheres>)
else()
  set(intact ${template_robot})
endif()
foreach(bytes half 1000)
  checker_test(refuses_a_truncated_library_${bytes} STATUS 3
    TRUNCATE ${intact} ${damaged}/librobot_free_spheres_${bytes}.so ${bytes}
    EXPECT "cannot load plugin library [^ ]*/librobot_free_spheres_${bytes}\\.so: it is damaged: it is cut short: the file has [0-9]+ bytes, but its [a-z ]+( [0-9]+ \\(of [0-9]+\\))? ends at byte [0-9]+"
    EXPECT "Fix: the file is incomplete or corrupt"
    ARGS ${damaged}/librobot_free_spheres_${bytes}.so)
endforeach()

# Something else given as the library: a text file is a plugin error (3) saying what it is; a path to nothing is
# an input error (2).
checker_test(refuses_a_text_file_as_a_library STATUS 3
  EXPECT "cannot load plugin library [^ ]*/template_robot\\.yaml: it is not an ELF file: it holds text \\(\"# A config"
  ARGS ${configs}/template_robot.yaml)
checker_test(names_a_missing_library STATUS 2
  EXPECT "dexplan-plugin-check: input error: [^ ]*/libnowhere\\.so: cannot read it: No such file or directory"
  ARGS ${damaged}/libnowhere.so)

# A plugin that segfaults in every check of its tier: each of those checks fails as crashed, and the others
# (before and after) still run.
checker_test(reports_a_crashing_plugin STATUS 1
  EXPECT "crashed with SIGSEGV in Mechanics/crashing_mechanics\\.Case_no_contacts_at_rest"
  EXPECT "crashed with SIGSEGV in Mechanics/crashing_mechanics\\.UnusualQueriesGiveSoundResultsOrDexplanErrors"
  EXPECT "\\[       OK \\] Lifecycle/crashing_mechanics\\.RejectsCallsBeforeConfigure"
  EXPECT "\\[       OK \\] Mechanics/crashing_mechanics\\.RejectsBadInputs"
  EXPECT "dexplan-plugin-check: [0-9]+ checks crashed"
  ARGS ${crashing} --plugin crashing_mechanics)
# In the sanitizer build, AddressSanitizer's own SIGSEGV handler would end the child with exit status 1 instead of
# the signal; a plugin author's checker is not built so, and the check is for the signal.
set_tests_properties(conformance.reports_a_crashing_plugin PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=handle_segv=0:handle_sigbus=0")
# A plugin that never returns: the check fails after --test-timeout, and the next check runs.
checker_test(reports_a_hanging_plugin STATUS 1
  EXPECT "did not return within 1 s in Mechanics/hanging_mechanics\\.Case_no_contacts_at_rest"
  EXPECT "\\[       OK \\] Mechanics/hanging_mechanics\\.RejectsBadInputs"
  EXPECT "dexplan-plugin-check: 1 check did not return within 1 s"
  ARGS ${crashing} --plugin hanging_mechanics --test-timeout 1
       --gtest_filter=Mechanics/*.Case_no_contacts_at_rest:Mechanics/*.RejectsBadInputs)

checker_test(prints_its_usage STATUS 0
  EXPECT "usage: dexplan-plugin-check LIB\\.so"
  EXPECT "--kind KIND" EXPECT "--config FILE" EXPECT "--test-timeout SECONDS"
  EXPECT "GoogleTest's flags work too, e\\.g\\. --gtest_filter"
  REJECT "This program contains tests written using Google Test"
  ARGS --help)
checker_test(refuses_a_bad_timeout STATUS 2 EXPECT "--test-timeout 0: give the seconds each check may take"
  ARGS ${template_robot} --test-timeout 0)

# --config FILE: the plugin is checked with the author's config (three fingers, so three counts per pass), and a
# bad file is exit 2 naming its file, line and column.
checker_test(checks_with_the_authors_config STATUS 0
  EXPECT "configured with the config in [^ ]*template_robot\\.yaml"
  EXPECT "candidates reached per finger \\(of [0-9]+\\): [0-9]+, [0-9]+, [0-9]+\n"
  ARGS ${template_robot} --config ${configs}/template_robot.yaml)
# config_error_test(<name> <file in checker_configs> <regex after "FILE:">): exit 2 naming the file and position.
function(config_error_test name file expect)
  checker_test(${name} STATUS 2 EXPECT "dexplan-plugin-check: config error: [^ ]*/${file}:${expect}"
               ARGS ${template_robot} --config ${configs}/${file})
endfunction()
config_error_test(names_a_misspelled_config_key misspelled_key.yaml
  "2:1: unknown key 'fingrs' in robot 'template_robot' config. did you mean 'fingers'")
config_error_test(names_an_out_of_range_config_value out_of_range.yaml
  "1:10: 'fingers' in robot 'template_robot' config = 100 is out of range")
config_error_test(names_malformed_config_yaml malformed.yaml "[0-9]+:[0-9]+: this is not valid YAML")
config_error_test(refuses_a_config_that_is_not_a_map not_a_map.yaml
  "1:1: the config must be a map of parameter names to values")
config_error_test(refuses_a_recursive_config_alias recursive_alias.yaml
  "2:[0-9]+: the config nests deeper than 32 levels")
checker_test(names_a_missing_config_file STATUS 2
  EXPECT "input error: cannot read the config file [^ ]*no_such_config\\.yaml: No such file or directory"
  ARGS ${template_robot} --config ${configs}/no_such_config.yaml)

# The task tier: it passes a sound task, and fails, naming the call and the reason, one whose mode probabilities
# do not sum to 1 and one whose reward is NaN.
checker_test(accepts_a_sound_task STATUS 0
  EXPECT "7 tests from Task/simple_task \\("
  REJECT "FAILED"
  ARGS ${unsound_task} --plugin simple_task)
checker_test(names_unnormalised_mode_probabilities STATUS 1
  EXPECT "ModeProbabilities\\(1, 0\\) threw a contract violation: task 'unnormalised_mode_task': ModeProbabilities: returned probabilities that sum to 0\\.5[0-9]*, not 1"
  EXPECT "\\[  FAILED  \\] Task/unnormalised_mode_task\\.ModeProbabilitiesSumToOne"
  ARGS ${unsound_task} --plugin unnormalised_mode_task)
checker_test(names_a_nan_reward STATUS 1
  EXPECT "Level1Reward of the features of path 'single_pose' \\([^)]*\\), {travelled: 0, direct: 0, path_size: 1} threw a contract violation: task 'nan_reward_task': Level1Reward: returned -?nan, outside \\[0, 1\\]"
  EXPECT "\\[  FAILED  \\] Task/nan_reward_task\\.Level1FeaturesAndRewards"
  ARGS ${unsound_task} --plugin nan_reward_task)

# Skip messages (and failures) name their source file relative to the source tree, never a path of the machine
# the checker was built on.
# (The library's own path, in the build tree, may lie under the source tree: only the checker's sources count.)
string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" source_dir_regex "${PROJECT_SOURCE_DIR}/plugin-sdk/")
checker_test(skip_messages_name_no_build_machine_path STATUS 0
  EXPECT "plugin-sdk/conformance/robot_tier\\.cc:[0-9]+: Skipped"
  EXPECT "'template_robot' has no joint export"
  REJECT "${source_dir_regex}"
  ARGS ${template_robot} --gtest_filter=Robot/*.ExportsJointTrajectories)

# The urdf_hand robot with each hand dexplan ships (configs/robots/check_*.yaml, which place the hand where the
# checker's candidates are dense) passes every tier; a URDF or fingertip the plugin refuses is a config error
# (exit 2) naming the file, line and column of the config and what is wrong.
if(TARGET robot_urdf_hand)
  set(robots_dir ${PROJECT_SOURCE_DIR}/configs/robots)
  checker_test(urdf_hand_four_finger_hand STATUS 0
    EXPECT "configured with the config in [^ ]*check_four_finger_hand\\.yaml"
    EXPECT "at the identity object pose: candidates reached per finger \\(of [0-9]+\\): [1-9][0-9]*, [1-9][0-9]*, [1-9][0-9]*, [1-9][0-9]*\n"
    REJECT "FAILED" REJECT "Skipped"
    ARGS $<TARGET_FILE:robot_urdf_hand> --config ${robots_dir}/check_four_finger_hand.yaml)
  checker_test(urdf_hand_three_finger_hand STATUS 0
    EXPECT "configured with the config in [^ ]*check_three_finger_hand\\.yaml"
    EXPECT "at the identity object pose: candidates reached per finger \\(of [0-9]+\\): [1-9][0-9]*, [1-9][0-9]*, [1-9][0-9]*\n"
    REJECT "FAILED" REJECT "Skipped"
    ARGS $<TARGET_FILE:robot_urdf_hand> --config ${robots_dir}/check_three_finger_hand.yaml)
  set_tests_properties(conformance.urdf_hand_four_finger_hand conformance.urdf_hand_three_finger_hand PROPERTIES
                       LABELS unit)
  foreach(hand four_finger_hand three_finger_hand)
    dexplan_threads_test(urdf_hand_${hand} robot_urdf_hand --config ${robots_dir}/check_${hand}.yaml)
  endforeach()
  checker_test(urdf_hand_names_a_missing_fingertip_link STATUS 2
    EXPECT "dexplan-plugin-check: config error: [^ ]*/urdf_missing_tip\\.yaml:5:5: fingertip link 'finger_3_tip' is not in [^ ]*three_finger_hand\\.urdf"
    ARGS $<TARGET_FILE:robot_urdf_hand> --config ${configs}/urdf_missing_tip.yaml)
  checker_test(urdf_hand_names_a_joint_without_limits STATUS 2
    EXPECT "dexplan-plugin-check: config error: [^ ]*/urdf_no_limits\\.yaml:2:7: URDF [^ ]*/urdf_no_limits\\.urdf:5 is not a valid URDF: Joint \\[finger_joint\\] is of type REVOLUTE but it does not specify limits"
    ARGS $<TARGET_FILE:robot_urdf_hand> --config ${configs}/urdf_no_limits.yaml)
endif()
