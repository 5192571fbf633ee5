# The layering is enforced by the build: a module sees only the headers of the modules it links. Each probe is a
# one-line source compiled (never linked) as if it were one of a module's own sources, with exactly the include
# directories that module's sources get (its own, and those of its public and private dependencies); the test builds it and expects the include of a module above to be missing. A control probe that
# includes a declared dependency must build, so a failure means the include, not a broken probe.
#
#   dexplan_layering_probe(<name> MODULE <module> INCLUDE <header> [ALLOWED])
function(dexplan_layering_probe name)
  cmake_parse_arguments(PARSE_ARGV 1 P "ALLOWED" "MODULE;INCLUDE" "")
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cc)
  file(WRITE ${source} "// Layering probe: module ${P_MODULE} includes ${P_INCLUDE}.\n#include \"${P_INCLUDE}\"\n")
  set(target layering_probe_${name})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
  target_include_directories(${target} PRIVATE $<TARGET_PROPERTY:dexplan_${P_MODULE},INCLUDE_DIRECTORIES>)
  target_compile_definitions(${target} PRIVATE $<TARGET_PROPERTY:dexplan_${P_MODULE},COMPILE_DEFINITIONS>)
  add_dependencies(${target} dexplan_${P_MODULE})
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target})
  if(P_ALLOWED)
    set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK layering_probes LABELS unit)
  else()
    # The compiler's own words for a header it cannot find, naming the header.
    set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK layering_probes LABELS unit
                         PASS_REGULAR_EXPRESSION "${P_INCLUDE}: No such file or directory")
  endif()
endfunction()

# What the issue that introduced the module targets named as upward includes, and the cycle it broke.
dexplan_layering_probe(world_cannot_include_config MODULE world INCLUDE dexplan/config/task_file.h)
dexplan_layering_probe(plan_cannot_include_search MODULE plan INCLUDE dexplan/search/checks.h)
dexplan_layering_probe(search_cannot_include_config MODULE search INCLUDE dexplan/config/task_file.h)
dexplan_layering_probe(session_cannot_include_bench MODULE session INCLUDE dexplan/bench/suite.h)
if(TARGET dexplan_viewer)
  dexplan_layering_probe(plan_cannot_include_viewer MODULE plan INCLUDE dexplan/viewer/view.h)
endif()
# Controls: a declared dependency's header is found.
dexplan_layering_probe(plan_includes_modes MODULE plan INCLUDE dexplan/modes/contact_modes.h ALLOWED)
dexplan_layering_probe(config_includes_search MODULE config INCLUDE dexplan/search/options.h ALLOWED)
