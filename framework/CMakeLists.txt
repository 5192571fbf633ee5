# The framework: one library per module, each with its public headers in <module>/include/dexplan/<module>/ and
# visible to another module only through target_link_libraries, so that an include of a module that is not a
# declared dependency fails to compile (and a call into one fails to link: every module links with
# --no-undefined). The dependency order is in docs/architecture.md ("Modules and their dependencies").
#
#   dexplan_module(<name> SOURCES <file>... [DEPENDS <target>...] [PRIVATE_DEPENDS <target>...])
#
# defines the library dexplan_<name> (libdexplan_<name>.so, alias dexplan::<name>). DEPENDS are the modules (and
# libraries) its public headers include; PRIVATE_DEPENDS those only its sources use. Headers beside the sources
# (not under include/) are the module's own, seen by its sources and its tests only.
function(dexplan_module name)
  cmake_parse_arguments(PARSE_ARGV 1 M "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS")
  set(target dexplan_${name})
  add_library(${target} SHARED ${M_SOURCES})
  add_library(dexplan::${name} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC ${M_DEPENDS} PRIVATE ${M_PRIVATE_DEPENDS})
  target_link_options(${target} PRIVATE LINKER:--no-undefined)
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} EXPORT_NAME ${name})
  dexplan_warnings(${target})
  install(TARGETS ${target} EXPORT dexplanTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/dexplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
  set_property(GLOBAL APPEND PROPERTY DEXPLAN_FRAMEWORK_MODULES ${target})
endfunction()

# dexplan_module_tests(<module> <test target> SOURCES <file>... [LINK <target>...])
# A module's unit tests: linked with the module (and LINK), they see its own headers too; registered with ctest
# under the label `unit`. (One label only: gtest_discover_tests flattens a list given in PROPERTIES.)
function(dexplan_module_tests module target)
  cmake_parse_arguments(PARSE_ARGV 2 T "" "" "SOURCES;LINK")
  add_executable(${target} ${T_SOURCES})
  target_link_libraries(${target} PRIVATE dexplan_${module} ${T_LINK} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE $<TARGET_PROPERTY:dexplan_${module},SOURCE_DIR>)
  target_compile_definitions(${target} PRIVATE DEXPLAN_SHARED_DIR="${DEXPLAN_SHARED_DIR}"
                                               DEXPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dexplan_warnings(${target})
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# dexplan_module_bench(<module> <target> SOURCES <file>...): a Google Benchmark of the module (libbenchmark-dev),
# built when Google Benchmark is found, not run by ctest.
find_package(benchmark QUIET)
function(dexplan_module_bench module target)
  cmake_parse_arguments(PARSE_ARGV 2 B "" "" "SOURCES")
  if(NOT benchmark_FOUND)
    message(STATUS "dexplan: Google Benchmark not found (apt-get install libbenchmark-dev); ${target} is not built")
    return()
  endif()
  add_executable(${target} ${B_SOURCES})
  target_link_libraries(${target} PRIVATE dexplan_${module} benchmark::benchmark)
  target_include_directories(${target} PRIVATE $<TARGET_PROPERTY:dexplan_${module},SOURCE_DIR>)
  target_compile_definitions(${target} PRIVATE DEXPLAN_SHARED_DIR="${DEXPLAN_SHARED_DIR}")
  dexplan_warnings(${target})
endfunction()

# In dependency order: each module links only modules above it.
add_subdirectory(plugin_host)
add_subdirectory(world)
add_subdirectory(modes)
add_subdirectory(motion)
add_subdirectory(plan)
add_subdirectory(search)
add_subdirectory(config)
add_subdirectory(session)
if(DEXPLAN_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
add_subdirectory(bench)

# dexplan::framework: every module, for programs that plan with dexplan (examples/cpp_api).
get_property(dexplan_modules GLOBAL PROPERTY DEXPLAN_FRAMEWORK_MODULES)
add_library(dexplan_framework INTERFACE)
add_library(dexplan::framework ALIAS dexplan_framework)
target_link_libraries(dexplan_framework INTERFACE ${dexplan_modules})
set_target_properties(dexplan_framework PROPERTIES EXPORT_NAME framework)
install(TARGETS dexplan_framework EXPORT dexplanTargets)

add_subdirectory(cli)
if(DEXPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# --- the package `dexplan`: find_package(dexplan) gives dexplan::framework and the modules, from an install or
# from this build tree (<build>/lib/cmake/dexplan), as dexplan_sdk does for plugins.
include(CMakePackageConfigHelpers)
set(DEXPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dexplan)
install(EXPORT dexplanTargets NAMESPACE dexplan:: DESTINATION ${DEXPLAN_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dexplanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
configure_package_config_file(cmake/dexplanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dexplanConfig.cmake
  INSTALL_DESTINATION ${DEXPLAN_INSTALL_CMAKEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dexplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/dexplanConfigVersion.cmake
  DESTINATION ${DEXPLAN_INSTALL_CMAKEDIR})
set(DEXPLAN_BUILD_CMAKEDIR ${PROJECT_BINARY_DIR}/${DEXPLAN_INSTALL_CMAKEDIR})
export(EXPORT dexplanTargets NAMESPACE dexplan:: FILE ${DEXPLAN_BUILD_CMAKEDIR}/dexplanTargets.cmake)
configure_package_config_file(cmake/dexplanConfig.cmake.in ${DEXPLAN_BUILD_CMAKEDIR}/dexplanConfig.cmake
  INSTALL_DESTINATION ${DEXPLAN_INSTALL_CMAKEDIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR})
configure_file(${CMAKE_CURRENT_BINARY_DIR}/dexplanConfigVersion.cmake ${DEXPLAN_BUILD_CMAKEDIR}/dexplanConfigVersion.cmake
  COPYONLY)
