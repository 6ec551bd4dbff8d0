cmake_minimum_required(VERSION 3.20)
project(hyperbubble VERSION 0.1.0 DESCRIPTION "Spherical bubble dynamics in nonlinear Kelvin–Voigt media"
        LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

option(HB_WERROR "Treat warnings as errors on our code and the generated code" ON)
option(HB_BUILD_TESTS "Build the test suite (needs cmocka)" ON)
option(HB_COVERAGE "Instrument for line coverage (gcovr)" OFF)
option(HB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(HB_MODEL_DIRS "" CACHE STRING "Extra directories with model spec files (*.toml), ';'-separated")

# Warnings for every target of ours (generated code included); no -ffast-math.
set(HB_WARNINGS -Wall -Wextra -Wpedantic)
if(HB_WERROR)
  list(APPEND HB_WARNINGS -Werror)
endif()
if(HB_COVERAGE)
  add_compile_options(--coverage -O0)
  add_link_options(--coverage)
endif()
if(HB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(GSL REQUIRED)
include(cmake/python.cmake)   # HB_PYTHON: a Python 3 with sympy (build-time derivation)
include(cmake/derive.cmake)   # spec files -> generated C -> target hb_models

add_subdirectory(src)
include(python/package.cmake)  # the Python package (ctypes over libhyperbubble.so)

if(HB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
