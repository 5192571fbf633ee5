# framework/world: the object, the environment, environment-contact detection and the WorldView plugins see.
target_sources(dexplan_framework PRIVATE geometry.cc object.cc environment.cc contacts.cc world.cc shapes.cc fcl_util.cc)
# FCL through its CMake target only: its pkg-config flags inject -std=c++11.
target_link_libraries(dexplan_framework PRIVATE fcl assimp::assimp)

if(DEXPLAN_BUILD_TESTS)
  file(GLOB DEXPLAN_WORLD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cc)
  add_executable(dexplan_world_tests ${DEXPLAN_WORLD_TEST_SOURCES})
  target_link_libraries(dexplan_world_tests PRIVATE dexplan_framework GTest::gtest GTest::gtest_main)
  # Tests that read the original planner's task folders skip when ../shared is absent.
  target_compile_definitions(dexplan_world_tests PRIVATE DEXPLAN_SHARED_DIR="${DEXPLAN_SHARED_DIR}")
  dexplan_warnings(dexplan_world_tests)
  gtest_discover_tests(dexplan_world_tests DISCOVERY_TIMEOUT 60)

  # The contact-detection benchmark (Google Benchmark, libbenchmark-dev); not run by ctest.
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(dexplan_world_bench bench/contacts_bench.cc)
    target_link_libraries(dexplan_world_bench PRIVATE dexplan_framework benchmark::benchmark)
    target_compile_definitions(dexplan_world_bench PRIVATE DEXPLAN_SHARED_DIR="${DEXPLAN_SHARED_DIR}")
    dexplan_warnings(dexplan_world_bench)
  else()
    message(STATUS "dexplan: Google Benchmark not found (apt-get install libbenchmark-dev); dexplan_world_bench is not built")
  endif()
endif()
