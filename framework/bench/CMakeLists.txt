# framework/bench: suites and manifests, run records, running problems in worker processes, and reports
# (statistics in stats.cc, Markdown and JSON in report.cc, the SVG plot in success_plot.cc).
dexplan_module(bench SOURCES results.cc stats.cc number_format.cc report.cc success_plot.cc suite.cc runner.cc
  DEPENDS dexplan_config
  PRIVATE_DEPENDS dexplan_session dexplan_plan nlohmann_json::nlohmann_json $<TARGET_NAME_IF_EXISTS:dexplan_viewer>)
target_compile_definitions(dexplan_bench PRIVATE DEXPLAN_FRAMEWORK_VERSION="${PROJECT_VERSION}")
if(TARGET dexplan_viewer)
  target_compile_definitions(dexplan_bench PRIVATE DEXPLAN_HAVE_VIEWER=1)
endif()
if(DEXPLAN_BUILD_TESTS)
  dexplan_module_tests(bench dexplan_bench_tests SOURCES test/results_test.cc test/report_test.cc test/suite_test.cc)
endif()
