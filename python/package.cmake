# The Python package `hyperbubble` (python/hyperbubble, ctypes over libhyperbubble.so).
# Built into build/python/hyperbubble (PYTHONPATH=build/python), installed into the prefix's
# site-packages of HB_PACKAGE_PYTHON, the interpreter that has numpy: Debian's python3-numpy
# installs for /usr/bin/python3, not for the first python3 on PATH, so that one comes first.
set(HB_PACKAGE_PYTHON "" CACHE FILEPATH "Python 3 with numpy, for the hyperbubble package")
if(NOT HB_PACKAGE_PYTHON)
  foreach(_py IN ITEMS /usr/bin/python3 ${HB_PLOT_PYTHON} ${HB_PYTHON})
    if(_py)
      execute_process(COMMAND ${_py} -c "import numpy, tomllib" RESULT_VARIABLE _rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(HB_PACKAGE_PYTHON ${_py} CACHE FILEPATH "Python 3 with numpy" FORCE)
        break()
      endif()
    endif()
  endforeach()
endif()

set(_hb_pkg_src ${CMAKE_CURRENT_LIST_DIR}/hyperbubble)
set(_hb_pkg_out ${PROJECT_BINARY_DIR}/python/hyperbubble)
file(GLOB _hb_pkg_files CONFIGURE_DEPENDS ${_hb_pkg_src}/*.py)
set(_hb_pkg_built "")
foreach(_f IN LISTS _hb_pkg_files)
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${_hb_pkg_out}/${_n}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${_hb_pkg_out}/${_n}
                     DEPENDS ${_f} COMMENT "python/hyperbubble/${_n}" VERBATIM)
  list(APPEND _hb_pkg_built ${_hb_pkg_out}/${_n})
endforeach()
# Where the package finds the library and the CLI: the build tree's files here ...
file(GENERATE OUTPUT ${_hb_pkg_out}/_paths.py CONTENT
"# Written by CMake (python/package.cmake): the build tree's library and CLI.
LIBRARY = r'$<TARGET_FILE:hyperbubble_shared>'
CLI = r'$<TARGET_FILE:hyperbubble>'
DERIVE_ROOT = r'${PROJECT_SOURCE_DIR}'
")
add_custom_target(hb_python_package ALL DEPENDS ${_hb_pkg_built})
add_dependencies(hb_python_package hyperbubble_shared hyperbubble)

# ... and the installed ones, relative to the installed package (so --prefix and DESTDIR work).
set(HB_INSTALL_PYTHON_SITEDIR "" CACHE STRING
    "site-packages of HB_PACKAGE_PYTHON, relative to the prefix (empty: ask the interpreter)")
if(HB_PACKAGE_PYTHON AND NOT HB_INSTALL_PYTHON_SITEDIR)
  # Debian's interpreter reads PREFIX/lib/python3.X/dist-packages for /usr/local (its
  # posix_local scheme); elsewhere the posix_prefix scheme's site-packages.
  execute_process(COMMAND ${HB_PACKAGE_PYTHON} -c
    "import sysconfig as s, sys; v='%d.%d' % sys.version_info[:2]; print(('lib/python%s/dist-packages' % v) if 'posix_local' in s.get_scheme_names() else s.get_path('purelib', 'posix_prefix', vars={'base': '.', 'platbase': '.'})[2:])"
    OUTPUT_VARIABLE _hb_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _hb_site)
    set(HB_INSTALL_PYTHON_SITEDIR ${_hb_site} CACHE STRING "site-packages, relative to the prefix" FORCE)
  endif()
endif()
if(HB_INSTALL_PYTHON_SITEDIR)
  file(RELATIVE_PATH _hb_rel_lib /P/${HB_INSTALL_PYTHON_SITEDIR}/hyperbubble /P/${CMAKE_INSTALL_LIBDIR})
  # derive/ as src/lib/lib.cmake installs it (HB_INSTALL_PYTHONDIR there)
  file(RELATIVE_PATH _hb_rel_py /P/${HB_INSTALL_PYTHON_SITEDIR}/hyperbubble
       /P/${CMAKE_INSTALL_DATADIR}/hyperbubble/python)
  file(RELATIVE_PATH _hb_rel_bin /P/${HB_INSTALL_PYTHON_SITEDIR}/hyperbubble /P/${CMAKE_INSTALL_BINDIR})
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/python/install/_paths.py CONTENT
"# Written by CMake (python/package.cmake): the installed library and CLI, relative to here.
import os as _os
_here = _os.path.dirname(_os.path.abspath(__file__))
LIBRARY = _os.path.normpath(_os.path.join(_here, '${_hb_rel_lib}', '$<TARGET_FILE_NAME:hyperbubble_shared>'))
CLI = _os.path.normpath(_os.path.join(_here, '${_hb_rel_bin}', '$<TARGET_FILE_NAME:hyperbubble>'))
DERIVE_ROOT = _os.path.normpath(_os.path.join(_here, '${_hb_rel_py}'))
")
  install(FILES ${_hb_pkg_files} ${PROJECT_BINARY_DIR}/python/install/_paths.py
          DESTINATION ${HB_INSTALL_PYTHON_SITEDIR}/hyperbubble)
endif()
if(HB_PACKAGE_PYTHON)
  message(STATUS "hyperbubble: Python package for ${HB_PACKAGE_PYTHON} (installs to "
                 "PREFIX/${HB_INSTALL_PYTHON_SITEDIR})")
else()
  message(STATUS "hyperbubble: no Python with numpy found; the package is built but not tested "
                 "(apt-get install python3-numpy)")
endif()
