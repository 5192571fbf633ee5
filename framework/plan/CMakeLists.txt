# framework/plan: the Plan type, its files (plan.json, output.csv, execution.csv, written atomically) and the
# verifier, which checks a plan with the plugins and the world only, not the search.
dexplan_module(plan SOURCES plan.cc plan_json.cc plan_json_read.cc plan_csv.cc atomic_file.cc plan_io.cc plan_metrics.cc verify.cc
  DEPENDS dexplan::sdk nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS dexplan_modes)
if(DEXPLAN_BUILD_TESTS)
  dexplan_module_tests(plan dexplan_plan_tests SOURCES test/plan_files_test.cc LINK nlohmann_json::nlohmann_json)
endif()
