# The mechanics plugins dexplan ships (appendix I-C.1, II-A.2): quasistatic, quasidynamic, force_closure and none.
# Each is its own library, built with dexplan_add_plugin() against the SDK only; the contact-force code the first
# three share (common/) is compiled into each of them.
add_library(dexplan_mechanics_common STATIC common/contact_forces.cc)
target_include_directories(dexplan_mechanics_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(dexplan_mechanics_common PUBLIC dexplan::sdk)
set_target_properties(dexplan_mechanics_common PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
dexplan_warnings(dexplan_mechanics_common)

set(DEXPLAN_MECHANICS_PLUGINS quasistatic quasidynamic force_closure none)
foreach(id IN LISTS DEXPLAN_MECHANICS_PLUGINS)
  add_subdirectory(${id})
endforeach()

if(DEXPLAN_BUILD_TESTS)
  # The conformance checker passes every shipped mechanics plugin.
  foreach(id IN LISTS DEXPLAN_MECHANICS_PLUGINS)
    dexplan_conformance_test(mechanics_${id} mechanics_${id} --kind mechanics)
  endforeach()
  add_subdirectory(test)
endif()
