# The library (src/lib, with the library side of specialised code in src/specialise): scene,
# forcing, equations, solver, events, outputs, analysis -> `hyperbubble_lib` (libhyperbubble.a).
# The CLI (src/cli/cli.cmake) is built on it.
# The TOML parser is Debian's toml++ behind one C-callable C++ file (hb_toml.cpp).
find_package(tomlplusplus REQUIRED)

set(_hb_rt_dir ${CMAKE_CURRENT_LIST_DIR})
get_filename_component(_hb_sp_dir ${_hb_rt_dir}/../specialise ABSOLUTE)
get_filename_component(_hb_root ${_hb_rt_dir}/../.. ABSOLUTE)
set(HB_RUNTIME_SOURCES
  ${_hb_rt_dir}/hb_scene.c ${_hb_rt_dir}/hb_forcing.c ${_hb_rt_dir}/hb_equations.c
  ${_hb_rt_dir}/hb_solver.c ${_hb_rt_dir}/hb_ros.c ${_hb_rt_dir}/hb_lu.c ${_hb_rt_dir}/hb_events.c ${_hb_rt_dir}/hb_output.c
  ${_hb_rt_dir}/hb_analyze.c ${_hb_rt_dir}/hb_sha256.c ${_hb_rt_dir}/hb_json.c
  ${_hb_rt_dir}/hb_file.c ${_hb_rt_dir}/hb_elastic_eval.c ${_hb_rt_dir}/hb_sens.c
  ${_hb_rt_dir}/hb_thermal.c
  ${_hb_rt_dir}/hb_thermal_jac.c
  ${_hb_rt_dir}/hb_thermal_mass.c
  ${_hb_rt_dir}/hb_toml.cpp
  # the library side of specialised solvers and kernels (hb_specialised.h, hb_compiled.h)
  ${_hb_sp_dir}/compiled_main.c ${_hb_sp_dir}/hb_specialised.c
  ${_hb_sp_dir}/hb_specialised_thermal.c)

# Everything but the model tables, as objects: the library adds the generated models
# (hb_models); unit tests may add their own small registry instead.
add_library(hb_runtime_obj OBJECT ${HB_RUNTIME_SOURCES})
target_include_directories(hb_runtime_obj PUBLIC $<BUILD_INTERFACE:${_hb_rt_dir}>
                                                 $<BUILD_INTERFACE:${_hb_sp_dir}>)
target_link_libraries(hb_runtime_obj PUBLIC GSL::gsl tomlplusplus::tomlplusplus)
target_compile_options(hb_runtime_obj PRIVATE ${HB_WARNINGS})
# The gas amount's node loops (hb_thermal_mass.c) run at every right-hand side of a thermal
# scene held by CVODE: without errno for sqrt of a negative number (which nothing reads; the
# loops refuse such states before), GCC vectorises their square roots (the same results)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${_hb_rt_dir}/hb_thermal_mass.c PROPERTIES COMPILE_OPTIONS
                              -fno-math-errno)
endif()
target_compile_definitions(hb_runtime_obj PRIVATE HB_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(hb_runtime_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(TARGET hb_rk)
  target_link_libraries(hb_runtime_obj PUBLIC hb_rk)
  target_compile_definitions(hb_runtime_obj PRIVATE HB_HAVE_RK=1)
endif()

# SUNDIALS CVODE (Debian libsundials-dev) for solve.method = "cvode" on thermal scenes
# (hb_cvode.c); without it the build works and hb_scene.c refuses that method.
option(HB_WITH_CVODE "use SUNDIALS CVODE where it is found" ON)
set(HB_CVODE_LIBS "")
if(HB_WITH_CVODE)
  find_path(HB_CVODE_INCLUDE_DIR cvode/cvode.h)
  set(_hb_cvode_ok ${HB_CVODE_INCLUDE_DIR})
  foreach(_l sundials_cvode sundials_sunmatrixdense sundials_nvecserial)
    find_library(HB_LIB_${_l} ${_l})
    if(NOT HB_LIB_${_l})
      set(_hb_cvode_ok FALSE)
    endif()
    list(APPEND HB_CVODE_LIBS ${HB_LIB_${_l}})
  endforeach()
  if(NOT _hb_cvode_ok)
    set(HB_CVODE_LIBS "")
  endif()
endif()
if(HB_CVODE_LIBS)
  message(STATUS "hyperbubble: SUNDIALS CVODE found (solve.method = \"cvode\")")
  target_sources(hb_runtime_obj PRIVATE ${_hb_rt_dir}/hb_cvode.c)
  target_include_directories(hb_runtime_obj PRIVATE ${HB_CVODE_INCLUDE_DIR})
  target_link_libraries(hb_runtime_obj PUBLIC ${HB_CVODE_LIBS})
  target_compile_definitions(hb_runtime_obj PRIVATE HB_HAVE_CVODE=1)
  set_property(GLOBAL PROPERTY HB_HAVE_CVODE ON) # tests/thermal/test_cvode.c
else()
  message(STATUS "hyperbubble: SUNDIALS CVODE not found: solve.method = \"cvode\" refused")
endif()

if(TARGET hb_models)
  # The installable library carries the generated models' (and steppers') objects, so that
  # an embedding project links one archive: find_package(hyperbubble) -> hyperbubble::hyperbubble.
  set(_hb_lib_objects $<TARGET_OBJECTS:hb_runtime_obj> $<TARGET_OBJECTS:hb_models>)
  if(TARGET hb_rk)
    list(APPEND _hb_lib_objects $<TARGET_OBJECTS:hb_rk>)
  endif()
  add_library(hyperbubble_lib STATIC ${_hb_lib_objects})
  add_library(hyperbubble::hyperbubble ALIAS hyperbubble_lib)
  set_target_properties(hyperbubble_lib PROPERTIES OUTPUT_NAME hyperbubble EXPORT_NAME hyperbubble
    LINKER_LANGUAGE CXX)
  target_include_directories(hyperbubble_lib PUBLIC
    $<BUILD_INTERFACE:${_hb_rt_dir}> $<BUILD_INTERFACE:${_hb_sp_dir}>
    $<BUILD_INTERFACE:${_hb_rt_dir}/../rk>
    $<BUILD_INTERFACE:$<TARGET_PROPERTY:hb_models,INTERFACE_INCLUDE_DIRECTORIES>>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble>)
  target_link_libraries(hyperbubble_lib PUBLIC GSL::gsl tomlplusplus::tomlplusplus ${HB_CVODE_LIBS} m)
  if(HB_COVERAGE OR HB_SANITIZE)
    # an instrumented library needs its runtime in every program linked with it, embedding
    # projects' included (the installed package carries the flag)
    target_link_options(hyperbubble_lib INTERFACE
      $<$<BOOL:${HB_COVERAGE}>:--coverage> $<$<BOOL:${HB_SANITIZE}>:-fsanitize=address,undefined>)
  endif()

  # The same objects (all position-independent) as a shared library, libhyperbubble.so, for
  # hosts that load the library at run time: the Python package (python/, ctypes) opens it.
  # Not in the CMake package's export set: C users link the archive above.
  add_library(hyperbubble_shared SHARED ${_hb_lib_objects})
  set_target_properties(hyperbubble_shared PROPERTIES OUTPUT_NAME hyperbubble LINKER_LANGUAGE CXX)
  target_link_libraries(hyperbubble_shared PRIVATE GSL::gsl tomlplusplus::tomlplusplus ${HB_CVODE_LIBS} m)
  install(TARGETS hyperbubble_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

  # Install: library, headers, CMake package (find_package(hyperbubble)).  derive/ goes to
  # HB_INSTALL_PYTHONDIR, the headers generated C includes to HB_INSTALL_COMPILE_INCDIR
  # (cmake/hyperbubble_solver.cmake); the CLI finds both relative to its executable.
  set(HB_INSTALL_PYTHONDIR ${CMAKE_INSTALL_DATADIR}/hyperbubble/python)
  set(HB_INSTALL_COMPILE_INCDIR ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble/compile)
  include(CMakePackageConfigHelpers)
  set(HB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hyperbubble)
  install(TARGETS hyperbubble_lib EXPORT hyperbubbleTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble)
  install(FILES ${_hb_rt_dir}/hyperbubble.h ${_hb_rt_dir}/hb_model.h ${_hb_rt_dir}/hb_registry.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble)
  install(DIRECTORY ${_hb_root}/derive DESTINATION ${HB_INSTALL_PYTHONDIR}
          FILES_MATCHING PATTERN "*.py" PATTERN "*.toml" PATTERN "__pycache__" EXCLUDE)
  install(EXPORT hyperbubbleTargets NAMESPACE hyperbubble:: DESTINATION ${HB_INSTALL_CMAKEDIR})
  configure_package_config_file(${_hb_root}/cmake/hyperbubbleConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfig.cmake INSTALL_DESTINATION ${HB_INSTALL_CMAKEDIR}
    PATH_VARS CMAKE_INSTALL_BINDIR HB_INSTALL_COMPILE_INCDIR)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfigVersion.cmake
          DESTINATION ${HB_INSTALL_CMAKEDIR})
  # hyperbubble_add_solver() for find_package users
  install(FILES ${_hb_root}/cmake/hyperbubble_solver.cmake DESTINATION ${HB_INSTALL_CMAKEDIR})
endif()
