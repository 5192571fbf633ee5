# Tests of the shipped mechanics plugins with known answers, loading the built libraries through the real loader,
# and a benchmark of the quasi-static and quasi-dynamic checks (dexplan_mechanics_bench, not run by ctest).
set(mechanics_libraries
  DEXPLAN_MECHANICS_QUASISTATIC="$<TARGET_FILE:mechanics_quasistatic>"
  DEXPLAN_MECHANICS_QUASIDYNAMIC="$<TARGET_FILE:mechanics_quasidynamic>"
  DEXPLAN_MECHANICS_FORCE_CLOSURE="$<TARGET_FILE:mechanics_force_closure>"
  DEXPLAN_MECHANICS_NONE="$<TARGET_FILE:mechanics_none>")
set(mechanics_targets mechanics_quasistatic mechanics_quasidynamic mechanics_force_closure mechanics_none)

# mechanics_test.cc loads the built plugins; contact_forces_test.cc tests their shared code directly.
add_executable(dexplan_mechanics_tests mechanics_test.cc contact_forces_test.cc)
target_link_libraries(dexplan_mechanics_tests PRIVATE dexplan::sdk dexplan_mechanics_common GTest::gtest_main)
target_compile_definitions(dexplan_mechanics_tests PRIVATE ${mechanics_libraries})
add_dependencies(dexplan_mechanics_tests ${mechanics_targets})
dexplan_warnings(dexplan_mechanics_tests)
gtest_discover_tests(dexplan_mechanics_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(dexplan_mechanics_bench mechanics_bench.cc)
  target_link_libraries(dexplan_mechanics_bench PRIVATE dexplan::sdk benchmark::benchmark)
  target_compile_definitions(dexplan_mechanics_bench PRIVATE ${mechanics_libraries})
  add_dependencies(dexplan_mechanics_bench ${mechanics_targets})
  dexplan_warnings(dexplan_mechanics_bench)
else()
  message(STATUS "Google Benchmark not found: dexplan_mechanics_bench is not built (apt-get install libbenchmark-dev)")
endif()
