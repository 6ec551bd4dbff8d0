# The CLI `hyperbubble` (src/cli): run, analyze, verify, models, compile (the specialiser's
# front end, cmake/hyperbubble_solver.cmake) and sweep (sweep.cmake), on hyperbubble_lib.
# The plotting scripts it runs live in src/plot.
if(NOT TARGET hyperbubble_lib)
  return()
endif()
set(_hb_cli_dir ${CMAKE_CURRENT_LIST_DIR})
get_filename_component(_hb_plot_dir ${_hb_cli_dir}/../plot ABSOLUTE)
get_filename_component(_hb_root ${_hb_cli_dir}/../.. ABSOLUTE)

set(HB_CLI_SOURCES ${_hb_cli_dir}/cli_main.c ${_hb_cli_dir}/cli_run.c ${_hb_cli_dir}/cli_analyze.c
                   ${_hb_cli_dir}/cli_tools.c ${_hb_cli_dir}/cli_output.c ${_hb_cli_dir}/cli_models.c
                   ${_hb_cli_dir}/cli_fit.c ${_hb_cli_dir}/fit_core.c ${_hb_cli_dir}/fit_data.c
                   ${_hb_cli_dir}/fit_models.c)
add_executable(hyperbubble ${HB_CLI_SOURCES})
target_link_libraries(hyperbubble PRIVATE hyperbubble_lib)
target_compile_options(hyperbubble PRIVATE ${HB_WARNINGS})
target_compile_definitions(hyperbubble PRIVATE HB_CLI_HAVE_MODELS=1
  HB_PYTHON_EXE="${HB_PYTHON}")
# The build-time tooling of `verify`, `compile` and the sweep's kernels (src/cli/cli_tools.h):
# the source and build trees', or the installation's, found relative to the executable:
# derive/ in HB_INSTALL_PYTHONDIR, the generated C's headers in HB_INSTALL_COMPILE_INCDIR
# (cmake/hyperbubble_solver.cmake; both set in src/lib/lib.cmake).
file(RELATIVE_PATH _hb_rel_py ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${HB_INSTALL_PYTHONDIR})
target_compile_definitions(hyperbubble PRIVATE HB_DERIVE_PATH="${PROJECT_SOURCE_DIR}"
                                               HB_REL_PYTHONDIR="${_hb_rel_py}")
target_compile_definitions(hyperbubble PRIVATE
  HB_PLOT_SCRIPT_BUILD="${_hb_plot_dir}/hb_plot.py"
  HB_PLOT_SCRIPT_INSTALL="${CMAKE_INSTALL_FULL_DATADIR}/hyperbubble/hb_plot.py"
  HB_FIT_PLOT_SCRIPT_BUILD="${_hb_plot_dir}/hb_fit_plot.py"
  HB_FIT_PLOT_SCRIPT_INSTALL="${CMAKE_INSTALL_FULL_DATADIR}/hyperbubble/hb_fit_plot.py"
  HB_PLOT_PYTHON="${HB_PLOT_PYTHON}")
set_target_properties(hyperbubble PROPERTIES LINKER_LANGUAGE CXX)
include(${_hb_root}/cmake/hyperbubble_solver.cmake) # `hyperbubble compile`
hb_setup_compile_cli(hyperbubble)

install(TARGETS hyperbubble RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${_hb_plot_dir}/hb_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hyperbubble)
install(PROGRAMS ${_hb_plot_dir}/hb_fit_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hyperbubble)
install(FILES ${_hb_plot_dir}/hb_plot_common.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hyperbubble)

# Rewrite examples/expected/*.json from the current build (review the diff before committing):
#   cmake --build build --target hb_update_expected
if(TARGET hyperbubble)
  file(GLOB _hb_example_scenes CONFIGURE_DEPENDS ${_hb_root}/examples/*.toml)
  set(_hb_update_cmds "")
  foreach(_scene IN LISTS _hb_example_scenes)
    get_filename_component(_name ${_scene} NAME_WE)
    list(APPEND _hb_update_cmds COMMAND $<TARGET_FILE:hyperbubble> run examples/${_name}.toml
         --summary examples/expected/${_name}.json)
  endforeach()
  add_custom_target(hb_update_expected ${_hb_update_cmds} DEPENDS hyperbubble
                    WORKING_DIRECTORY ${_hb_root} COMMENT "Rewriting examples/expected/*.json" VERBATIM)
endif()
