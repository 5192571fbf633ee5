# The plugin SDK: everything a plugin author depends on. Installed as the CMake package `dexplan_sdk`.
set(DEXPLAN_SDK_VERSION_MAJOR 2)
set(DEXPLAN_SDK_VERSION_MINOR 4)
set(DEXPLAN_SDK_VERSION_PATCH 0)
set(DEXPLAN_SDK_VERSION ${DEXPLAN_SDK_VERSION_MAJOR}.${DEXPLAN_SDK_VERSION_MINOR}.${DEXPLAN_SDK_VERSION_PATCH})
set(DEXPLAN_SDK_VERSION ${DEXPLAN_SDK_VERSION} PARENT_SCOPE)
set(DEXPLAN_SDK_VERSION_MAJOR ${DEXPLAN_SDK_VERSION_MAJOR} PARENT_SCOPE)
configure_file(include/dexplan/sdk/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/dexplan/sdk/version.h @ONLY)

add_library(dexplan_sdk SHARED
  src/config.cc
  src/contact.cc
  src/elf_check.cc
  src/solvers.cc
  src/errors.cc
  src/math.cc
  src/mechanics.cc
  src/optimizer.cc
  src/plugin.cc
  src/plugin_library.cc
  src/random.cc
  src/robot.cc
  src/task.cc
  src/timing.cc
  src/types.cc
)
add_library(dexplan::sdk ALIAS dexplan_sdk)
target_include_directories(dexplan_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(dexplan_sdk PUBLIC cxx_std_17)
target_link_libraries(dexplan_sdk PUBLIC Eigen3::Eigen PRIVATE Boost::filesystem Boost::system ${CMAKE_DL_LIBS})
set_target_properties(dexplan_sdk PROPERTIES
  VERSION ${DEXPLAN_SDK_VERSION} SOVERSION ${DEXPLAN_SDK_VERSION_MAJOR}
  EXPORT_NAME sdk
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
dexplan_warnings(dexplan_sdk)

include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/dexplan_add_plugin.cmake)
# Make the helper available to the rest of this build.
set(DEXPLAN_SDK_CMAKE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/cmake CACHE INTERNAL "")

add_subdirectory(conformance)
if(DEXPLAN_BUILD_TESTS)
  add_subdirectory(test)
endif()

# --- install: headers, library, CMake package, helper ---------------------------------------------------------
include(CMakePackageConfigHelpers)
set(DEXPLAN_SDK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dexplan_sdk)
install(DIRECTORY include/dexplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/dexplan/sdk/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dexplan/sdk)
install(TARGETS dexplan_sdk EXPORT dexplan_sdkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT dexplan_sdkTargets NAMESPACE dexplan:: DESTINATION ${DEXPLAN_SDK_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/dexplan_sdkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/dexplan_sdkConfig.cmake
  INSTALL_DESTINATION ${DEXPLAN_SDK_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dexplan_sdkConfigVersion.cmake
  VERSION ${DEXPLAN_SDK_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/dexplan_sdkConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/dexplan_sdkConfigVersion.cmake
  cmake/dexplan_add_plugin.cmake
  cmake/DexplanRequire.cmake
  DESTINATION ${DEXPLAN_SDK_INSTALL_CMAKEDIR})

# --- the build tree as an SDK: the same package files in <build>/lib/cmake/dexplan_sdk (the build tree mirrors the
# install: bin/, lib/, lib/dexplan/plugins, share/dexplan/templates), so that -DCMAKE_PREFIX_PATH=<build> finds the
# SDK as it finds an install, and plugins build against a build tree without `cmake --install`.
set(DEXPLAN_SDK_BUILD_CMAKEDIR ${PROJECT_BINARY_DIR}/${DEXPLAN_SDK_INSTALL_CMAKEDIR})
export(EXPORT dexplan_sdkTargets NAMESPACE dexplan:: FILE ${DEXPLAN_SDK_BUILD_CMAKEDIR}/dexplan_sdkTargets.cmake)
configure_package_config_file(cmake/dexplan_sdkConfig.cmake.in
  ${DEXPLAN_SDK_BUILD_CMAKEDIR}/dexplan_sdkConfig.cmake
  INSTALL_DESTINATION ${DEXPLAN_SDK_INSTALL_CMAKEDIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR}
  PATH_VARS CMAKE_INSTALL_LIBDIR CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
configure_file(${CMAKE_CURRENT_BINARY_DIR}/dexplan_sdkConfigVersion.cmake
               ${DEXPLAN_SDK_BUILD_CMAKEDIR}/dexplan_sdkConfigVersion.cmake COPYONLY)
configure_file(cmake/dexplan_add_plugin.cmake ${DEXPLAN_SDK_BUILD_CMAKEDIR}/dexplan_add_plugin.cmake COPYONLY)
configure_file(cmake/DexplanRequire.cmake ${DEXPLAN_SDK_BUILD_CMAKEDIR}/DexplanRequire.cmake COPYONLY)
