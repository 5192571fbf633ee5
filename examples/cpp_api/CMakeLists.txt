# Planning from C++ with dexplan::framework. Built by dexplan's own build, and on its own against an installed
# dexplan (or a dexplan build tree):
#   cmake -S examples/cpp_api -B build-example -DCMAKE_PREFIX_PATH=<dexplan prefix or build folder>
#   cmake --build build-example && build-example/plan_a_task configs/pushing.yaml
cmake_minimum_required(VERSION 3.25)
project(dexplan_cpp_api_example LANGUAGES CXX)

if(NOT TARGET dexplan::framework)
  find_package(dexplan 0.1 REQUIRED)
endif()

add_executable(plan_a_task plan_a_task.cc)
target_link_libraries(plan_a_task PRIVATE dexplan::framework)
