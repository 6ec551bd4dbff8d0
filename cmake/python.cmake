# Find a Python 3 interpreter that can import sympy, mpmath and tomllib (build-time only).
# Debian 12's /usr/bin/python3 with python3-sympy (the documented dependency, and the sympy that
# generated/MANIFEST records) comes first, so that the build, CI and a fresh machine derive with
# it and derive.fresh compares bytes; a python3 on PATH otherwise.
set(HB_PYTHON "" CACHE FILEPATH "Python 3 interpreter with sympy (derive/ runs on it)")
find_program(_hb_py_candidate NAMES python3 python NO_CACHE)
set(_hb_candidates /usr/bin/python3 ${_hb_py_candidate})
list(REMOVE_DUPLICATES _hb_candidates)
set(_hb_py_ok "")   # candidates that work, with their sympy versions
foreach(_py IN LISTS _hb_candidates)
  if(_py)
    execute_process(COMMAND ${_py} -c "import sympy, mpmath, tomllib; print(sympy.__version__)"
                    RESULT_VARIABLE _rc OUTPUT_VARIABLE _ver ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(_rc EQUAL 0)
      list(APPEND _hb_py_ok "${_py}=${_ver}")
      if(NOT HB_PYTHON)
        set(HB_PYTHON ${_py} CACHE FILEPATH "Python 3 interpreter with sympy" FORCE)
      endif()
    endif()
  endif()
endforeach()
# HB_PYTHON's sympy, and another interpreter with a different sympy if there is one: the test
# derive.fresh_other_sympy derives with it and checks numerical equivalence with generated/.
set(HB_SYMPY_VERSION "")
set(HB_OTHER_PYTHON "")
foreach(_e IN LISTS _hb_py_ok)
  string(REGEX REPLACE "=[^=]*$" "" _py "${_e}")
  string(REGEX REPLACE "^.*=" "" _ver "${_e}")
  if(_py STREQUAL HB_PYTHON)
    set(HB_SYMPY_VERSION ${_ver})
  endif()
endforeach()
if(NOT HB_SYMPY_VERSION AND HB_PYTHON)
  execute_process(COMMAND ${HB_PYTHON} -c "import sympy; print(sympy.__version__)"
                  OUTPUT_VARIABLE HB_SYMPY_VERSION ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
foreach(_e IN LISTS _hb_py_ok)
  string(REGEX REPLACE "=[^=]*$" "" _py "${_e}")
  string(REGEX REPLACE "^.*=" "" _ver "${_e}")
  if(NOT HB_OTHER_PYTHON AND NOT _ver STREQUAL HB_SYMPY_VERSION)
    set(HB_OTHER_PYTHON ${_py})
  endif()
endforeach()
if(NOT HB_PYTHON)
  message(FATAL_ERROR
    "hyperbubble needs Python >= 3.11 with sympy at build time (derive/ generates the models).\n"
    "Install Debian's package:   apt-get install python3-sympy\n"
    "or point CMake at one:      cmake -DHB_PYTHON=/path/to/python3 ...")
endif()
message(STATUS "hyperbubble: derive/ runs on ${HB_PYTHON} (sympy ${HB_SYMPY_VERSION})")
file(STRINGS ${PROJECT_SOURCE_DIR}/generated/MANIFEST _hb_manifest_sympy REGEX "^sympy ")
string(REPLACE "sympy " "" _hb_manifest_sympy "${_hb_manifest_sympy}")
if(NOT _hb_manifest_sympy STREQUAL HB_SYMPY_VERSION)
  message(STATUS "hyperbubble: generated/ was made with sympy ${_hb_manifest_sympy}: derive.fresh "
                 "checks numerical equivalence, not bytes (Debian 12: apt-get install python3-sympy)")
endif()

# A Python with matplotlib for optional plots (Debian's python3-matplotlib installs for /usr/bin/python3).
set(HB_PLOT_PYTHON "" CACHE FILEPATH "Python 3 with matplotlib, for --plot and figures (optional)")
if(NOT HB_PLOT_PYTHON)
  foreach(_py IN ITEMS /usr/bin/python3 ${_hb_py_candidate})
    if(_py)
      execute_process(COMMAND ${_py} -c "import matplotlib" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(HB_PLOT_PYTHON ${_py} CACHE FILEPATH "Python 3 with matplotlib" FORCE)
        break()
      endif()
    endif()
  endforeach()
endif()
if(HB_PLOT_PYTHON)
  message(STATUS "hyperbubble: plots use ${HB_PLOT_PYTHON}")
else()
  message(STATUS "hyperbubble: no Python with matplotlib found; --plot will say what to install (python3-matplotlib)")
endif()
