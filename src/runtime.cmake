# Runtime: scene, forcing, equations, solver, outputs, analysis -> library
# `hyperbubble_lib` (libhyperbubble.a); the CLI `hyperbubble` is built on it.
# The TOML parser is Debian's toml++ behind one C-callable C++ file (hb_toml.cpp).
find_package(tomlplusplus REQUIRED)

set(_hb_rt_dir ${CMAKE_CURRENT_LIST_DIR})
set(HB_RUNTIME_SOURCES
  ${_hb_rt_dir}/hb_scene.c ${_hb_rt_dir}/hb_forcing.c ${_hb_rt_dir}/hb_equations.c
  ${_hb_rt_dir}/hb_solver.c ${_hb_rt_dir}/hb_events.c ${_hb_rt_dir}/hb_output.c
  ${_hb_rt_dir}/compiled_main.c ${_hb_rt_dir}/hb_specialised.c ${_hb_rt_dir}/hb_analyze.c
  ${_hb_rt_dir}/hb_sha256.c ${_hb_rt_dir}/hb_json.c ${_hb_rt_dir}/hb_file.c
  ${_hb_rt_dir}/hb_toml.cpp)

# Everything but the model tables, as objects: the library adds the generated models
# (hb_models); unit tests may add their own small registry instead.
add_library(hb_runtime_obj OBJECT ${HB_RUNTIME_SOURCES})
target_include_directories(hb_runtime_obj PUBLIC $<BUILD_INTERFACE:${_hb_rt_dir}>)
target_link_libraries(hb_runtime_obj PUBLIC GSL::gsl tomlplusplus::tomlplusplus)
target_compile_options(hb_runtime_obj PRIVATE ${HB_WARNINGS})
target_compile_definitions(hb_runtime_obj PRIVATE HB_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(hb_runtime_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(TARGET hb_rk)
  target_link_libraries(hb_runtime_obj PUBLIC hb_rk)
  target_compile_definitions(hb_runtime_obj PRIVATE HB_HAVE_RK=1)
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
    $<BUILD_INTERFACE:${_hb_rt_dir}>
    $<BUILD_INTERFACE:$<TARGET_PROPERTY:hb_models,INTERFACE_INCLUDE_DIRECTORIES>>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble>)
  target_link_libraries(hyperbubble_lib PUBLIC GSL::gsl tomlplusplus::tomlplusplus m)

  set(HB_CLI_SOURCES ${_hb_rt_dir}/cli_main.c ${_hb_rt_dir}/cli_run.c ${_hb_rt_dir}/cli_analyze.c
                     ${_hb_rt_dir}/cli_tools.c ${_hb_rt_dir}/cli_output.c ${_hb_rt_dir}/cli_models.c)
  add_executable(hyperbubble ${HB_CLI_SOURCES})
  target_link_libraries(hyperbubble PRIVATE hyperbubble_lib)
  target_compile_options(hyperbubble PRIVATE ${HB_WARNINGS})
  target_compile_definitions(hyperbubble PRIVATE HB_CLI_HAVE_MODELS=1
    HB_PYTHON_EXE="${HB_PYTHON}")
  # The build-time tooling of `verify`, `compile` and the sweep's kernels (src/cli_tools.h):
  # the source and build trees', or the installation's, found relative to the executable:
  # derive/ in HB_INSTALL_PYTHONDIR, the generated C's headers in HB_INSTALL_COMPILE_INCDIR
  # (cmake/hyperbubble_solver.cmake).
  set(HB_INSTALL_PYTHONDIR ${CMAKE_INSTALL_DATADIR}/hyperbubble/python)
  set(HB_INSTALL_COMPILE_INCDIR ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble/compile)
  file(RELATIVE_PATH _hb_rel_py ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${HB_INSTALL_PYTHONDIR})
  target_compile_definitions(hyperbubble PRIVATE HB_DERIVE_PATH="${PROJECT_SOURCE_DIR}"
                                                 HB_REL_PYTHONDIR="${_hb_rel_py}")
  target_compile_definitions(hyperbubble PRIVATE
    HB_PLOT_SCRIPT_BUILD="${_hb_rt_dir}/hb_plot.py"
    HB_PLOT_SCRIPT_INSTALL="${CMAKE_INSTALL_FULL_DATADIR}/hyperbubble/hb_plot.py"
    HB_PLOT_PYTHON="${HB_PLOT_PYTHON}")
  set_target_properties(hyperbubble PROPERTIES LINKER_LANGUAGE CXX)
  include(${_hb_rt_dir}/../cmake/hyperbubble_solver.cmake) # `hyperbubble compile`
  hb_setup_compile_cli(hyperbubble)

  # Install: library, headers, CLI, plot script, CMake package (find_package(hyperbubble)).
  include(CMakePackageConfigHelpers)
  set(HB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/hyperbubble)
  install(TARGETS hyperbubble_lib EXPORT hyperbubbleTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble)
  install(TARGETS hyperbubble RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${_hb_rt_dir}/hyperbubble.h ${_hb_rt_dir}/hb_model.h ${_hb_rt_dir}/hb_registry.h
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble)
  install(PROGRAMS ${_hb_rt_dir}/hb_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hyperbubble)
  install(FILES ${_hb_rt_dir}/hb_plot_common.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hyperbubble)
  install(DIRECTORY ${_hb_rt_dir}/../derive DESTINATION ${HB_INSTALL_PYTHONDIR}
          FILES_MATCHING PATTERN "*.py" PATTERN "*.toml" PATTERN "__pycache__" EXCLUDE)
  install(EXPORT hyperbubbleTargets NAMESPACE hyperbubble:: DESTINATION ${HB_INSTALL_CMAKEDIR})
  configure_package_config_file(${_hb_rt_dir}/../cmake/hyperbubbleConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfig.cmake INSTALL_DESTINATION ${HB_INSTALL_CMAKEDIR}
    PATH_VARS CMAKE_INSTALL_BINDIR HB_INSTALL_COMPILE_INCDIR)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/hyperbubbleConfigVersion.cmake
          DESTINATION ${HB_INSTALL_CMAKEDIR})
  # hyperbubble_add_solver() for find_package users
  install(FILES ${_hb_rt_dir}/../cmake/hyperbubble_solver.cmake DESTINATION ${HB_INSTALL_CMAKEDIR})
endif()

# Rewrite examples/expected/*.json from the current build (review the diff before committing):
#   cmake --build build --target hb_update_expected
if(TARGET hyperbubble)
  file(GLOB _hb_example_scenes CONFIGURE_DEPENDS ${_hb_rt_dir}/../examples/*.toml)
  set(_hb_update_cmds "")
  foreach(_scene IN LISTS _hb_example_scenes)
    get_filename_component(_name ${_scene} NAME_WE)
    list(APPEND _hb_update_cmds COMMAND $<TARGET_FILE:hyperbubble> run examples/${_name}.toml
         --summary examples/expected/${_name}.json)
  endforeach()
  get_filename_component(_hb_root ${_hb_rt_dir}/.. ABSOLUTE)
  add_custom_target(hb_update_expected ${_hb_update_cmds} DEPENDS hyperbubble
                    WORKING_DIRECTORY ${_hb_root} COMMENT "Rewriting examples/expected/*.json" VERBATIM)
endif()
