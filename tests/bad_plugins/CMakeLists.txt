# Real plugin libraries, each broken in one way, in a folder of its own under ${DEXPLAN_BAD_PLUGIN_DIR}, so that a
# test or task file can search exactly one of them. tests/plugin_host_test.cc checks the message each one gets.
set(root ${DEXPLAN_BAD_PLUGIN_DIR})

# Built with the SDK's helper, as a plugin author would.
function(bad_plugin name folder kind id)
  dexplan_add_plugin(bad_${name} KIND ${kind} SOURCES ${ARGN} PLUGINS ${id} OUTPUT_DIRECTORY ${root}/${folder} NO_INSTALL)
endfunction()

# Built by hand (no generated entry point; the source brings its own or none), with an index file so the host
# finds it by id.
function(bad_plugin_by_hand name kind id)
  add_library(bad_${name} MODULE ${ARGN})
  target_link_libraries(bad_${name} PRIVATE dexplan::sdk)
  set_target_properties(bad_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${root}/${name})
  dexplan_write_plugin_index(bad_${name} ${kind} ${root}/${name} ${id})
endfunction()

bad_plugin_by_hand(wrong_sdk_major robot wrong_major wrong_sdk_major.cc)
bad_plugin(misaligned misaligned robot misaligned misaligned.cc)
target_compile_definitions(bad_misaligned PRIVATE EIGEN_MAX_STATIC_ALIGN_BYTES=0)
bad_plugin_by_hand(no_entry_point robot no_entry no_entry_point.cc)
bad_plugin(twin_a twins robot twin twin_a.cc)
bad_plugin(twin_b twins robot twin twin_b.cc)
bad_plugin_by_hand(null_factory robot null_factory null_factory.cc)
bad_plugin_by_hand(returns_null robot returns_null returns_null.cc)
bad_plugin_by_hand(old_robot_interface robot old_robot old_robot_interface.cc)
bad_plugin(throwing_constructor throwing_constructor robot throwing_ctor throwing_constructor.cc)
bad_plugin_by_hand(unresolved_symbol robot unresolved unresolved_symbol.cc unresolved_entry.cc)
bad_plugin(throws_foreign throws_foreign robot throws_foreign throws_foreign.cc)
bad_plugin(wrong_slot wrong_slot mechanics a_mechanics_plugin wrong_slot.cc)

# A robot compiled against a copy of the SDK headers in which RelocationPath has one more member: the host must
# refuse it from its manifest's layout table, naming dexplan::RelocationPath.
set(changed_sdk ${CMAKE_CURRENT_BINARY_DIR}/changed_sdk/include)
file(GLOB sdk_headers RELATIVE ${PROJECT_SOURCE_DIR}/plugin-sdk/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/plugin-sdk/include/dexplan/sdk/*.h)
foreach(header IN LISTS sdk_headers)
  configure_file(${PROJECT_SOURCE_DIR}/plugin-sdk/include/${header} ${changed_sdk}/${header} COPYONLY)
endforeach()
file(READ ${PROJECT_SOURCE_DIR}/plugin-sdk/include/dexplan/sdk/robot.h robot_header)
string(REPLACE "  std::vector<int> order;\n" "  std::vector<int> order;\n  int added_without_a_version_bump = 0;\n"
       changed_robot_header "${robot_header}")
if(changed_robot_header STREQUAL robot_header)
  message(FATAL_ERROR "tests/bad_plugins: cannot find RelocationPath::order in robot.h to change its layout")
endif()
file(WRITE ${changed_sdk}/dexplan/sdk/robot.h "${changed_robot_header}")
bad_plugin(changed_layout changed_layout robot changed_layout changed_layout.cc)
target_include_directories(bad_changed_layout BEFORE PRIVATE ${changed_sdk})

add_custom_target(dexplan_bad_plugins DEPENDS
  bad_wrong_sdk_major bad_misaligned bad_no_entry_point bad_twin_a bad_twin_b bad_null_factory bad_returns_null
  bad_old_robot_interface bad_throwing_constructor bad_unresolved_symbol bad_throws_foreign bad_wrong_slot bad_changed_layout)

# A mechanics plugin that finds every step feasible while claiming to check forces (for the conformance checker's
# mechanics tier).
bad_plugin(unsound_mechanics unsound_mechanics mechanics unsound_mechanics unsound_mechanics.cc)
add_dependencies(dexplan_bad_plugins bad_unsound_mechanics)

# An optimiser whose results sink into the environment (for the conformance checker's optimizer tier).
bad_plugin(penetrating_optimizer penetrating_optimizer optimizer penetrating_optimizer penetrating_optimizer.cc)
add_dependencies(dexplan_bad_plugins bad_penetrating_optimizer)

# Planar arms for the conformance checker's robot tier: planar_arm is correct, arm_wrong_fk's forward kinematics do
# not invert its inverse kinematics, arm_wrong_reach's ReachableSurfacePoints ignores the object pose,
# arm_stateful_sampler's contact sampler gives other contacts for the same seed, arm_shifting_visuals's visual
# geometry has other elements for other joints.
dexplan_add_plugin(bad_inconsistent_robot KIND robot SOURCES inconsistent_robot.cc
                   PLUGINS planar_arm arm_wrong_fk arm_wrong_reach arm_stateful_sampler arm_shifting_visuals
                   OUTPUT_DIRECTORY ${root}/inconsistent_robot NO_INSTALL)
dexplan_warnings(bad_inconsistent_robot)
add_dependencies(dexplan_bad_plugins bad_inconsistent_robot)

# Mechanics plugins that segfault or hang in their first check (for the process isolation of bench and batch).
dexplan_add_plugin(bad_crashing_mechanics KIND mechanics SOURCES crashing_mechanics.cc
                   PLUGINS crashing_mechanics hanging_mechanics OUTPUT_DIRECTORY ${root}/crashing_mechanics NO_INSTALL)
add_dependencies(dexplan_bad_plugins bad_crashing_mechanics)

# Task plugins for the conformance checker's task tier: simple_task passes it, unnormalised_mode_task's mode
# probabilities do not sum to 1, nan_reward_task's Level-1 reward is NaN on a path that stays at its start; and
# for its threads tier: round_robin_task's relocation weights depend on a static counter all its instances share.
dexplan_add_plugin(bad_unsound_task KIND task SOURCES unsound_task.cc
                   PLUGINS simple_task unnormalised_mode_task nan_reward_task round_robin_task
                   OUTPUT_DIRECTORY ${root}/unsound_task NO_INSTALL)
dexplan_warnings(bad_unsound_task)
add_dependencies(dexplan_bad_plugins bad_unsound_task)
