# The plugin templates: installed with the SDK so that `dexplan new-plugin` and new_plugin.cmake work from an
# install, and copied into the build tree's share/dexplan/templates so that they work from the build tree the same
# way (the build tree mirrors the install). tests/sdk_export builds each one out of tree against both.
# A new plugin asks for the SDK's major version: keep the template's find_package in step with it.
file(READ CMakeLists.txt.in template_build_file)
if(NOT template_build_file MATCHES "find_package\\(dexplan_sdk ${DEXPLAN_SDK_VERSION_MAJOR} REQUIRED\\)")
  message(FATAL_ERROR "templates/CMakeLists.txt.in must ask for find_package(dexplan_sdk ${DEXPLAN_SDK_VERSION_MAJOR} "
                      "REQUIRED), the SDK's major version")
endif()
set(template_files new_plugin.cmake CMakeLists.txt.in)
foreach(kind robot mechanics task optimizer)
  file(GLOB kind_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  list(APPEND template_files ${kind_files})
endforeach()
foreach(f IN LISTS template_files)
  configure_file(${f} ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/dexplan/templates/${f} COPYONLY)
endforeach()
install(DIRECTORY robot mechanics task optimizer DESTINATION ${CMAKE_INSTALL_DATADIR}/dexplan/templates)
install(FILES new_plugin.cmake CMakeLists.txt.in DESTINATION ${CMAKE_INSTALL_DATADIR}/dexplan/templates)
