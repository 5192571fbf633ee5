cmake_minimum_required(VERSION 3.25)
project(dexplan VERSION 0.1.0 DESCRIPTION "Dexterous manipulation planning by hierarchical contact exploration" LANGUAGES CXX)

option(DEXPLAN_BUILD_TESTS "Build the unit, cross-module and conformance tests" ON)
option(DEXPLAN_BUILD_PLUGINS "Build the plugins shipped with dexplan" ON)
option(DEXPLAN_BUILD_VIEWER "Build the HTML plan viewer (plan.html; needs Node.js and the viewer's npm packages)" ON)
option(DEXPLAN_BUILD_PYTHON "Build the Python module dexplan (pybind11), where Python 3 development files, pybind11 and NumPy are found" ON)
option(DEXPLAN_BUILD_FUZZERS "Build the libFuzzer fuzzers of tests/fuzz (clang; the fuzz preset) instead of their replays" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/plugin-sdk/cmake)
include(DexplanRequire)

# Every dependency comes from a Debian 12 package; a missing one stops here with the package to install.
dexplan_require(Eigen3 3.3 DEBIAN libeigen3-dev)
dexplan_require(fcl 0.7 DEBIAN libfcl-dev)
dexplan_require(assimp DEBIAN libassimp-dev)
dexplan_require(urdfdom DEBIAN liburdfdom-dev)
dexplan_require(Boost 1.74 DEBIAN "libboost1.74-dev libboost-filesystem1.74-dev libboost-system1.74-dev"
                COMPONENTS filesystem system)
dexplan_require(Ceres DEBIAN libceres-dev)
dexplan_require(yaml-cpp DEBIAN libyaml-cpp-dev)
dexplan_require(CLI11 DEBIAN libcli11-dev)
dexplan_require(nlohmann_json 3 DEBIAN nlohmann-json3-dev)
# GoogleTest is needed for the plugin conformance checker, which every build ships, not only for the tests.
dexplan_require(GTest DEBIAN libgtest-dev)

# The build tree mirrors the install tree, so the host finds plugins the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(DEXPLAN_PLUGIN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/dexplan/plugins)
set(DEXPLAN_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/dexplan/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

# Warnings for our own code only (targets opt in with dexplan_warnings()).
function(dexplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                                           -Woverloaded-virtual -Wnull-dereference -Wformat=2)
endfunction()

if(DEXPLAN_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  # Every test has a ctest label: unit (fast, no planning: modules, the SDK, plugins, conformance checks), e2e
  # (plans, or runs the dexplan binary), browser (the viewer in chromium), slow (installs and builds out of tree),
  # parallel (concurrency: what the tsan preset runs under ThreadSanitizer). `ctest -L unit` (the quick preset)
  # runs the unit tests; .ci/run runs them all, and the parallel ones again in the ThreadSanitizer build.
  # dexplan_label_directory_tests(<label>) labels the tests add_test() made in the calling folder that have none.
  function(dexplan_label_directory_tests label)
    get_property(tests DIRECTORY PROPERTY TESTS)
    foreach(t IN LISTS tests)
      get_test_property(${t} LABELS labels)
      if(NOT labels)
        set_tests_properties(${t} PROPERTIES LABELS ${label})
      endif()
    endforeach()
  endfunction()
  # Tests that read ../shared (the original planner's task folders and reference data) skip when it is absent.
  get_filename_component(DEXPLAN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
  # The tests labelled parallel check concurrency (the threads tier of dexplan-plugin-check on every plugin); the
  # tsan preset runs them under ThreadSanitizer with these options: stop at the first report, so that a race fails
  # a check whose child process ends with _exit. (No suppressions: the Debian libraries the plugins use, which are
  # not instrumented, have given no false report.) The global property DEXPLAN_PARALLEL_TEST_TARGETS lists what
  # they run; the target dexplan_parallel_test_targets builds it (the tsan build preset builds only that).
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=thread")
    set(DEXPLAN_TSAN ON)
  endif()
  set(DEXPLAN_TSAN_OPTIONS "halt_on_error=1")
  # dexplan_threads_test(<name> <plugin target> [checker arguments...]): conformance.<name>.threads, the threads
  # tier of dexplan-plugin-check alone on the target's library (label parallel), with a check time limit of 300 s
  # rather than 60: ThreadSanitizer runs it 5 to 15 times slower.
  function(dexplan_threads_test name target)
    add_test(NAME conformance.${name}.threads
             COMMAND dexplan_plugin_check $<TARGET_FILE:${target}> ${ARGN} --gtest_filter=Threads/* --test-timeout 300)
    set_tests_properties(conformance.${name}.threads PROPERTIES LABELS parallel
                         ENVIRONMENT "TSAN_OPTIONS=${DEXPLAN_TSAN_OPTIONS}")
    set_property(GLOBAL APPEND PROPERTY DEXPLAN_PARALLEL_TEST_TARGETS ${target})
  endfunction()
  # dexplan_conformance_test(<name> <plugin target> [checker arguments...]): conformance.<name>, every tier of
  # dexplan-plugin-check on the target's library (label unit), and dexplan_threads_test.
  function(dexplan_conformance_test name target)
    add_test(NAME conformance.${name} COMMAND dexplan_plugin_check $<TARGET_FILE:${target}> ${ARGN})
    set_tests_properties(conformance.${name} PROPERTIES LABELS unit)
    dexplan_threads_test(${name} ${target} ${ARGN})
  endfunction()
endif()

add_subdirectory(plugin-sdk)
add_subdirectory(framework)
if(DEXPLAN_BUILD_PLUGINS)
  add_subdirectory(plugins)
endif()
add_subdirectory(templates)
add_subdirectory(examples)
if(DEXPLAN_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(configs/robots)
elseif(DEXPLAN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(DEXPLAN_BUILD_TESTS)
  get_property(parallel_targets GLOBAL PROPERTY DEXPLAN_PARALLEL_TEST_TARGETS)
  add_custom_target(dexplan_parallel_test_targets)
  add_dependencies(dexplan_parallel_test_targets dexplan_plugin_check ${parallel_targets})
  if(TARGET dexplan_parallel_tests)
    add_dependencies(dexplan_parallel_test_targets dexplan_parallel_tests)
  endif()
endif()
