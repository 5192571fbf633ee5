# framework/world: the object, the environment, environment-contact detection and the WorldView plugins see.
# FCL through its CMake target only: its pkg-config flags inject -std=c++11.
dexplan_module(world
  SOURCES description.cc geometry.cc object.cc environment.cc contacts.cc world.cc shapes.cc fcl_util.cc
  DEPENDS dexplan::sdk
  PRIVATE_DEPENDS fcl assimp::assimp)
if(DEXPLAN_BUILD_TESTS)
  file(GLOB world_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cc)
  dexplan_module_tests(world dexplan_world_tests SOURCES ${world_test_sources})
  # The contact-detection benchmark.
  dexplan_module_bench(world dexplan_world_bench SOURCES bench/contacts_bench.cc)
endif()
