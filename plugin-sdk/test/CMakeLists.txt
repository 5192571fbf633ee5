add_executable(dexplan_sdk_tests
  config_test.cc
  contact_test.cc
  errors_test.cc
  interfaces_test.cc
  math_test.cc
  random_test.cc
  solvers_test.cc
)
target_link_libraries(dexplan_sdk_tests PRIVATE dexplan::sdk GTest::gtest GTest::gtest_main)
dexplan_warnings(dexplan_sdk_tests)
gtest_discover_tests(dexplan_sdk_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Property tests against GLPK, which is linked into this test binary only (GPL-3; never into a library).
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  add_executable(dexplan_sdk_glpk_tests glpk_property_test.cc)
  target_include_directories(dexplan_sdk_glpk_tests PRIVATE ${GLPK_INCLUDE_DIR})
  target_link_libraries(dexplan_sdk_glpk_tests PRIVATE dexplan::sdk ${GLPK_LIBRARY} GTest::gtest GTest::gtest_main)
  dexplan_warnings(dexplan_sdk_glpk_tests)
  gtest_discover_tests(dexplan_sdk_glpk_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
else()
  message(FATAL_ERROR "The solver property tests need GLPK: sudo apt-get install libglpk-dev (or run ./setup.sh)")
endif()
