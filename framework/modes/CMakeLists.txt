# framework/modes: contact-mode enumeration (contacting/separating, sticking/sliding) and the mode of a velocity.
dexplan_module(modes SOURCES contact_modes.cc DEPENDS dexplan::sdk)
if(DEXPLAN_BUILD_TESTS)
  dexplan_module_tests(modes dexplan_modes_tests SOURCES test/contact_modes_test.cc)
  dexplan_module_bench(modes dexplan_modes_bench SOURCES bench/modes_bench.cc)
endif()
