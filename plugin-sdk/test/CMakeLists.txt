add_executable(dexplan_sdk_tests
  config_test.cc
  contact_test.cc
  errors_test.cc
  interfaces_test.cc
  random_test.cc
  solvers_test.cc
)
target_link_libraries(dexplan_sdk_tests PRIVATE dexplan::sdk GTest::gtest GTest::gtest_main)
dexplan_warnings(dexplan_sdk_tests)
gtest_discover_tests(dexplan_sdk_tests DISCOVERY_TIMEOUT 60)
