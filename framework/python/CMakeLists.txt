# framework/python (DEXPLAN_BUILD_PYTHON): the Python module `dexplan`, a pybind11 binding of the framework's
# public API (Debian's pybind11-dev, python3-dev, python3-numpy; setup.sh installs them). The package is assembled
# in <build>/python/dexplan (importable from the build tree with PYTHONPATH=<build>/python) and installed into the
# prefix's Python site-packages (DEXPLAN_PYTHON_INSTALL_DIR, relative to the prefix).
# The Python whose NumPy and pybind11 it is built for: the first python3 on the PATH with NumPy, else Debian's
# /usr/bin/python3 (a pyenv or other python3 ahead of it on the PATH may lack Debian's NumPy); -DPython3_EXECUTABLE
# chooses another.
if(NOT Python3_EXECUTABLE)
  find_program(dexplan_path_python NAMES python3 NO_CACHE)
  foreach(candidate IN ITEMS ${dexplan_path_python} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE no_numpy OUTPUT_QUIET ERROR_QUIET)
    if(no_numpy EQUAL 0)
      set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "The Python the module dexplan is built for")
      break()
    endif()
  endforeach()
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "dexplan: the Python module is not built (Python 3 development files or pybind11 not found: "
                 "run ./setup.sh, or apt-get install python3-dev pybind11-dev python3-numpy)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(STATUS "dexplan: the Python module is not built (NumPy not found: run ./setup.sh, or apt-get install "
                 "python3-numpy)")
  return()
endif()

set(DEXPLAN_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "The build tree's Python package folder")
pybind11_add_module(dexplan_python MODULE NO_EXTRAS module.cc)
target_link_libraries(dexplan_python PRIVATE dexplan_session dexplan_config dexplan_plan dexplan_plugin_host
                                             dexplan_search)
target_compile_definitions(dexplan_python PRIVATE DEXPLAN_VERSION="${PROJECT_VERSION}")
if(TARGET dexplan_viewer)
  target_link_libraries(dexplan_python PRIVATE dexplan_viewer)
  target_compile_definitions(dexplan_python PRIVATE DEXPLAN_HAVE_VIEWER=1)
endif()
# Installed, the package is three folders below the prefix's lib (lib/python3.X/site-packages/dexplan, or Debian's
# lib/python3/dist-packages/dexplan).
file(RELATIVE_PATH python_to_lib /lib/python3/dist-packages/dexplan /${CMAKE_INSTALL_LIBDIR})
set_target_properties(dexplan_python PROPERTIES
  OUTPUT_NAME _dexplan
  LIBRARY_OUTPUT_DIRECTORY ${DEXPLAN_PYTHON_BUILD_DIR}/dexplan
  DEXPLAN_INSTALL_RPATH "$ORIGIN/${python_to_lib}")
dexplan_warnings(dexplan_python)

set(python_sources dexplan/__init__.py dexplan/_errors.py)
foreach(source IN LISTS python_sources)
  configure_file(${source} ${DEXPLAN_PYTHON_BUILD_DIR}/${source} COPYONLY)
endforeach()
# Installed where the Python it was built for reads packages from under the prefix given at install time
# (install_package.cmake): the user's site-packages for --prefix ~/.local, Debian's dist-packages for /usr/local and
# /usr, lib/python3.X/site-packages elsewhere (then on PYTHONPATH).
install(CODE "
  set(DEXPLAN_PYTHON \"${Python3_EXECUTABLE}\")
  set(DEXPLAN_PYTHON_MODULE \"$<TARGET_FILE:dexplan_python>\")
  set(DEXPLAN_PYTHON_RPATH \"$<TARGET_PROPERTY:dexplan_python,DEXPLAN_INSTALL_RPATH>\")
  set(DEXPLAN_PYTHON_SOURCES \"${DEXPLAN_PYTHON_BUILD_DIR}/dexplan/__init__.py;${DEXPLAN_PYTHON_BUILD_DIR}/dexplan/_errors.py\")
  include(\"${CMAKE_CURRENT_SOURCE_DIR}/install_package.cmake\")")

if(DEXPLAN_BUILD_TESTS)
  # The pytest tests beside the module, one ctest test per file (label e2e: they plan), with the build tree's
  # package first on the path.
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS e2e TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${DEXPLAN_PYTHON_BUILD_DIR};DEXPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};DEXPLAN_SHARED_DIR=${DEXPLAN_SHARED_DIR};DEXPLAN_TEST_PLUGIN_DIR=${PROJECT_BINARY_DIR}/tests/plugins;DEXPLAN_THREADS=1")
  endforeach()
endif()
