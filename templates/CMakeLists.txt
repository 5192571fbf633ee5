# The plugin templates: installed with the SDK so that `dexplan new-plugin` and new_plugin.cmake work from an
# install, and copied into the build tree's share/dexplan/templates so that they work from the build tree the same
# way (the build tree mirrors the install). tests/sdk_export builds each one out of tree against both.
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
