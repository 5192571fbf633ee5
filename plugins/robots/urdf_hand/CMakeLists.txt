# urdf_hand: any hand described in URDF plus a few lines of YAML. The URDF reading, kinematics and reach grids are
# a static library of their own (urdf_hand_core), which the plugin, the unit tests and the IK benchmark link.
add_library(urdf_hand_core STATIC model.cc kinematics.cc)
set_target_properties(urdf_hand_core PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(urdf_hand_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(urdf_hand_core PUBLIC dexplan::sdk PRIVATE urdfdom::urdfdom_model assimp::assimp Ceres::ceres)
dexplan_warnings(urdf_hand_core)

# The fuzz preset builds no plugins, only the URDF reader for tests/fuzz/urdf_fuzzer.cc: the library alone.
if(DEXPLAN_URDF_HAND_CORE_ONLY)
  return()
endif()

find_package(ompl QUIET)
if(NOT ompl_FOUND AND NOT OMPL_FOUND)
  message(FATAL_ERROR "dexplan: OMPL is missing (the urdf_hand robot's relocation paths); install it with: "
                      "apt-get install libompl-dev libboost-serialization1.74-dev")
endif()

dexplan_add_plugin(robot_urdf_hand KIND robot SOURCES urdf_hand.cc collision.cc relocation.cc parameters.cc visual.cc
                   PLUGINS urdf_hand
                   LINK_LIBRARIES urdf_hand_core fcl ${OMPL_LIBRARIES})
target_include_directories(robot_urdf_hand SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
dexplan_warnings(robot_urdf_hand)
dexplan_robot_plugin_tests(robot_urdf_hand test/urdf_hand_test.cc TEST_PREFIX "urdf_hand."
                           CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures/check.yaml)

if(DEXPLAN_BUILD_TESTS)
  target_compile_definitions(dexplan_urdf_hand_tests PRIVATE
                             URDF_HAND_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures")
  add_executable(dexplan_urdf_hand_core_tests test/model_test.cc test/kinematics_test.cc)
  target_link_libraries(dexplan_urdf_hand_core_tests PRIVATE urdf_hand_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(dexplan_urdf_hand_core_tests PRIVATE
                             URDF_HAND_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures")
  dexplan_warnings(dexplan_urdf_hand_core_tests)
  # LSAN_OPTIONS: assimp leaks on some of the meshes it refuses (tests/fuzz/lsan_libraries.supp); ours stay checked.
  gtest_discover_tests(dexplan_urdf_hand_core_tests TEST_PREFIX "urdf_hand." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/fuzz/lsan_libraries.supp")
endif()

# The IK benchmark (Google Benchmark, not run by ctest): dexplan_urdf_hand_bench.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(dexplan_urdf_hand_bench bench/ik_bench.cc)
  target_link_libraries(dexplan_urdf_hand_bench PRIVATE urdf_hand_core benchmark::benchmark)
  target_compile_definitions(dexplan_urdf_hand_bench PRIVATE URDF_HAND_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/test/fixtures")
  dexplan_warnings(dexplan_urdf_hand_bench)
endif()
