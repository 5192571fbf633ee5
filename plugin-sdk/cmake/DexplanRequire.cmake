# dexplan_require(<Package> [version] DEBIAN "<debian packages>" [COMPONENTS ...])
# find_package(<Package>) that stops configuration with the Debian packages to install when it is missing.
macro(dexplan_require name)
  cmake_parse_arguments(_dxr "" "DEBIAN" "COMPONENTS" ${ARGN})
  set(_dxr_version ${_dxr_UNPARSED_ARGUMENTS})
  if(_dxr_COMPONENTS)
    find_package(${name} ${_dxr_version} QUIET COMPONENTS ${_dxr_COMPONENTS})
  else()
    find_package(${name} ${_dxr_version} QUIET)
  endif()
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "dexplan needs ${name} ${_dxr_version}, which was not found.\n"
      "On Debian 12 install it with:\n"
      "    sudo apt-get install ${_dxr_DEBIAN}\n"
      "or run ./setup.sh from the dexplan source tree, which installs every dependency.")
  endif()
endmacro()
