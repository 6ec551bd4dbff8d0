# Find a Python 3 interpreter that can import sympy and mpmath (build-time only).
# The pyenv python3 on these machines has it; Debian's python3-sympy otherwise.
set(HB_PYTHON "" CACHE FILEPATH "Python 3 interpreter with sympy (derive/ runs on it)")
if(NOT HB_PYTHON)
  find_program(_hb_py_candidate NAMES python3 python NO_CACHE)
  set(_hb_candidates ${_hb_py_candidate} /usr/bin/python3)
  foreach(_py IN LISTS _hb_candidates)
    if(_py)
      execute_process(COMMAND ${_py} -c "import sympy, mpmath, tomllib; print(sympy.__version__)"
                      RESULT_VARIABLE _rc OUTPUT_VARIABLE _ver ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(_rc EQUAL 0)
        set(HB_PYTHON ${_py} CACHE FILEPATH "Python 3 interpreter with sympy" FORCE)
        set(HB_SYMPY_VERSION ${_ver} CACHE INTERNAL "")
        break()
      endif()
    endif()
  endforeach()
endif()
if(NOT HB_PYTHON)
  message(FATAL_ERROR
    "hyperbubble needs Python >= 3.11 with sympy at build time (derive/ generates the models).\n"
    "Install Debian's package:   apt-get install python3-sympy\n"
    "or point CMake at one:      cmake -DHB_PYTHON=/path/to/python3 ...")
endif()
message(STATUS "hyperbubble: derive/ runs on ${HB_PYTHON} (sympy ${HB_SYMPY_VERSION})")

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
