# Installs the Python package dexplan (run by `cmake --install`, with DEXPLAN_PYTHON, DEXPLAN_PYTHON_MODULE,
# DEXPLAN_PYTHON_RPATH and DEXPLAN_PYTHON_SOURCES set) into the folder under the install prefix that the Python it
# was built for reads: its user site-packages when the prefix is its user base (~/.local), Debian's
# lib/python3.X/dist-packages for /usr/local and lib/python3/dist-packages for /usr, else lib/python3.X/site-packages.
execute_process(COMMAND "${DEXPLAN_PYTHON}" -c "
import os, site, sys, sysconfig
prefix = os.path.realpath(sys.argv[1])
v = '%d.%d' % sys.version_info[:2]
debian = 'deb_system' in sysconfig.get_scheme_names()
if os.path.realpath(site.getuserbase()) == prefix:
    print(site.getusersitepackages())
elif debian and prefix == '/usr':
    print(os.path.join(prefix, 'lib/python3/dist-packages'))
elif debian:
    print(os.path.join(prefix, 'lib/python' + v + '/dist-packages'))
else:
    print(os.path.join(prefix, 'lib/python' + v + '/site-packages'))
" "${CMAKE_INSTALL_PREFIX}" OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "dexplan: cannot ask ${DEXPLAN_PYTHON} where its packages go; reinstall it, or configure with "
                      "-DDEXPLAN_BUILD_PYTHON=OFF")
endif()
file(INSTALL ${DEXPLAN_PYTHON_SOURCES} DESTINATION "$ENV{DESTDIR}${site}/dexplan")
file(INSTALL ${DEXPLAN_PYTHON_MODULE} DESTINATION "$ENV{DESTDIR}${site}/dexplan")
get_filename_component(module_name "${DEXPLAN_PYTHON_MODULE}" NAME)
file(RPATH_SET FILE "$ENV{DESTDIR}${site}/dexplan/${module_name}" NEW_RPATH "${DEXPLAN_PYTHON_RPATH}")
execute_process(COMMAND "${DEXPLAN_PYTHON}" -c
                  "import os, sys; print(any(p and os.path.realpath(p) == os.path.realpath(sys.argv[1]) for p in sys.path))"
                  "${site}"
                OUTPUT_VARIABLE on_path OUTPUT_STRIP_TRAILING_WHITESPACE)
if(on_path STREQUAL "True")
  message(STATUS "dexplan: the Python package is in ${site}/dexplan: import dexplan")
else()
  message(STATUS "dexplan: the Python package is in ${site}/dexplan, which ${DEXPLAN_PYTHON} does not read: add "
                 "${site} to PYTHONPATH")
endif()
