# @NAME@: a dexplan robot plugin, built against the installed dexplan SDK.
#   cmake -S . -B build [-DCMAKE_PREFIX_PATH=<dexplan install prefix>]
#   cmake --build build
#   ctest --test-dir build        # runs the conformance checker on the plugin
# The library and its index land in build/lib/dexplan/plugins; add that folder to `plugin_paths` in a task file
# (or to DEXPLAN_PLUGIN_PATH) and name the plugin: `robot: {plugin: @NAME@}`.
cmake_minimum_required(VERSION 3.25)
project(@NAME@ LANGUAGES CXX)

find_package(dexplan_sdk 1 REQUIRED)

dexplan_add_plugin(@NAME@ KIND robot SOURCES @NAME@.cc PLUGINS @NAME@)
target_compile_options(@NAME@ PRIVATE -Wall -Wextra)

enable_testing()
add_test(NAME @NAME@_conformance COMMAND dexplan::plugin_check $<TARGET_FILE:@NAME@> --kind robot)
