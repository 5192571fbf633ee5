# Makes a new dexplan plugin folder from a template.
#
#   cmake -DKIND=robot -DNAME=my_hand [-DDEST=<folder>] -P new_plugin.cmake
#
# KIND is robot, mechanics, task or optimizer; NAME is the plugin id ([a-z][a-z0-9_]*), also the folder, target
# and source file name. The new folder <DEST>/<NAME> builds as it is against the dexplan SDK these templates belong
# to (installed, or a build tree) and passes the conformance checker; fill in its Do... methods. The message at the
# end gives the exact commands.
cmake_minimum_required(VERSION 3.25)

set(kinds robot mechanics task optimizer)
if(NOT DEFINED KIND OR NOT KIND IN_LIST kinds)
  message(FATAL_ERROR "new_plugin: set -DKIND= to one of: ${kinds}")
endif()
if(NOT DEFINED NAME OR NOT NAME MATCHES "^[a-z][a-z0-9_]*$")
  message(FATAL_ERROR "new_plugin: set -DNAME= to the plugin id, matching [a-z][a-z0-9_]* (e.g. my_hand)")
endif()
if(NOT DEFINED DEST OR DEST STREQUAL "")
  set(DEST ".")
endif()
get_filename_component(DEST "${DEST}" ABSOLUTE)
set(out "${DEST}/${NAME}")
if(EXISTS "${out}")
  message(FATAL_ERROR "new_plugin: ${out} already exists; choose another name or folder")
endif()

# my_hand -> MyHand
string(REPLACE "_" ";" parts "${NAME}")
set(CLASS "")
foreach(part IN LISTS parts)
  if(part STREQUAL "")
    continue()
  endif()
  string(SUBSTRING "${part}" 0 1 first)
  string(TOUPPER "${first}" first)
  string(SUBSTRING "${part}" 1 -1 rest)
  string(APPEND CLASS "${first}${rest}")
endforeach()
if(CLASS MATCHES "^[0-9]")
  set(CLASS "Plugin${CLASS}")
endif()

set(template_dir "${CMAKE_CURRENT_LIST_DIR}/${KIND}")
file(GLOB files RELATIVE "${template_dir}" "${template_dir}/*")
foreach(f IN LISTS files)
  set(target "${f}")
  if(f STREQUAL "plugin.cc")
    set(target "${NAME}.cc")
  endif()
  configure_file("${template_dir}/${f}" "${out}/${target}" @ONLY)
endforeach()
# One build file serves every kind.
configure_file("${CMAKE_CURRENT_LIST_DIR}/CMakeLists.txt.in" "${out}/CMakeLists.txt" @ONLY)

# The dexplan these templates belong to: <prefix>/share/dexplan/templates, installed or in a build tree (which
# mirrors the install); its SDK package is what the new plugin builds against.
get_filename_component(prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
file(GLOB sdk_config "${prefix}/lib/cmake/dexplan_sdk/dexplan_sdkConfig.cmake"
                     "${prefix}/lib/*/cmake/dexplan_sdk/dexplan_sdkConfig.cmake")
if(sdk_config)
  set(prefix_arg " -DCMAKE_PREFIX_PATH=${prefix}")
  set(prefix_note "")
else()
  set(prefix_arg "")
  set(prefix_note "\n  (add -DCMAKE_PREFIX_PATH=<dexplan prefix> when dexplan's SDK is not installed where CMake looks)")
endif()
# A hand with a URDF needs no C++: the other way to add one.
set(urdf_note "")
if(KIND STREQUAL "robot")
  set(urdf_note "
  A hand described by a URDF needs no C++: dexplan new-plugin robot NAME --urdf path/to/hand.urdf writes a task
  file for the urdf_hand robot plugin instead, with the URDF's leaf links as fingertips")
endif()
message(STATUS "Created the ${KIND} plugin '${NAME}' (class ${CLASS}) in ${out}
  Build and check it:
    cmake -S ${out} -B ${out}/build${prefix_arg} && cmake --build ${out}/build && ctest --test-dir ${out}/build${prefix_note}
  Use it from a task file:
    plugin_paths: [${out}/build/lib/dexplan/plugins]
    ${KIND}: {plugin: ${NAME}}${urdf_note}")
