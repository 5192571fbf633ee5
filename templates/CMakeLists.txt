# The plugin templates: installed with the SDK so that `dexplan new-plugin` and new_plugin.cmake work from an
# install; tested by tests/sdk_export, which builds each one out of tree against the installed SDK.
install(DIRECTORY robot mechanics task optimizer DESTINATION ${CMAKE_INSTALL_DATADIR}/dexplan/templates)
install(FILES new_plugin.cmake CMakeLists.txt.in DESTINATION ${CMAKE_INSTALL_DATADIR}/dexplan/templates)
