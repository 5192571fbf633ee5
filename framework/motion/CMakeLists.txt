# framework/motion: the velocity under a contact mode, projection onto maintained contacts, projected integration.
dexplan_module(motion SOURCES motion.cc DEPENDS dexplan::sdk PRIVATE_DEPENDS dexplan_modes)
if(DEXPLAN_BUILD_TESTS)
  dexplan_module_tests(motion dexplan_motion_tests SOURCES test/motion_test.cc LINK dexplan_modes dexplan_world)
  dexplan_module_bench(motion dexplan_motion_bench SOURCES bench/motion_bench.cc)
endif()
