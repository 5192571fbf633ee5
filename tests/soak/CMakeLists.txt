# One process planning many tasks through the C++ API: no leak (LeakSanitizer in the sanitizer build) and flat
# memory. The test plans a short round robin (its exit status says it all: LeakSanitizer fails it at exit); the
# soak runs it with --plans 200.
add_executable(dexplan_plan_many plan_many.cc)
target_link_libraries(dexplan_plan_many PRIVATE dexplan_framework)
dexplan_warnings(dexplan_plan_many)
if(DEXPLAN_BUILD_PLUGINS)
  set(soak_tasks pushing.yaml pick_card.yaml flip_against_wall_quasistatic.yaml inhand_protocol_4_fingers.yaml
                 ddhand_push_reorient.yaml delta_planar_reorient.yaml)
  list(TRANSFORM soak_tasks PREPEND ${PROJECT_SOURCE_DIR}/configs/)
  add_test(NAME soak.one_process_plans_many_tasks_with_flat_memory
           COMMAND dexplan_plan_many --plans 12 --time-budget 2 ${soak_tasks})
  set_tests_properties(soak.one_process_plans_many_tasks_with_flat_memory PROPERTIES
    LABELS "e2e;slow" TIMEOUT 900)
endif()
