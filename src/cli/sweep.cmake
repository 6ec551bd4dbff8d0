# Sweeps: `hyperbubble sweep` (src/cli/cli_sweep.c, sweep_grid.c, cli_sweep_kernel.c) in the CLI, with
# OpenMP when the compiler has it (serial otherwise), and `hyperbubble-mpi` (the same CLI
# with the sweep's points also dealt out over MPI ranks) when MPI is found.
if(TARGET hyperbubble)
  set(_hb_sw_dir ${CMAKE_CURRENT_LIST_DIR})
  find_package(OpenMP COMPONENTS C)
  find_package(MPI COMPONENTS C QUIET)

  function(_hb_sweep_setup target)
    target_sources(${target} PRIVATE ${_hb_sw_dir}/cli_sweep.c ${_hb_sw_dir}/sweep_grid.c
                                     ${_hb_sw_dir}/cli_sweep_kernel.c)
    # compiled sweep kernels (hb_kernel.h) are dlopen'ed and resolve libhyperbubble's symbols
    # against the executable: export them (-rdynamic)
    target_link_libraries(${target} PRIVATE ${CMAKE_DL_LIBS})
    set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
    target_compile_definitions(${target} PRIVATE
      HB_SWEEP_PLOT_SCRIPT_BUILD="${_hb_sw_dir}/../plot/hb_sweep_plot.py"
      HB_SWEEP_PLOT_SCRIPT_INSTALL="${CMAKE_INSTALL_FULL_DATADIR}/hyperbubble/hb_sweep_plot.py")
    if(OpenMP_C_FOUND)
      target_link_libraries(${target} PRIVATE OpenMP::OpenMP_C)
    endif()
  endfunction()

  _hb_sweep_setup(hyperbubble)
  install(PROGRAMS ${_hb_sw_dir}/../plot/hb_sweep_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hyperbubble)
  if(OpenMP_C_FOUND)
    message(STATUS "hyperbubble sweep: OpenMP ${OpenMP_C_VERSION}")
  else()
    message(STATUS "hyperbubble sweep: no OpenMP, points run serially")
  endif()

  option(HB_SWEEP_MPI "Build hyperbubble-mpi (sweeps over MPI ranks) when MPI is found" ON)
  if(HB_SWEEP_MPI AND MPI_C_FOUND)
    get_target_property(_hb_cli_src hyperbubble SOURCES)
    list(FILTER _hb_cli_src EXCLUDE REGEX "(cli_sweep|sweep_grid|cli_sweep_kernel)\\.c$")
    get_target_property(_hb_cli_defs hyperbubble COMPILE_DEFINITIONS)
    get_target_property(_hb_cli_libs hyperbubble LINK_LIBRARIES)
    add_executable(hyperbubble-mpi ${_hb_cli_src})
    target_compile_definitions(hyperbubble-mpi PRIVATE ${_hb_cli_defs} HB_SWEEP_MPI=1)
    target_link_libraries(hyperbubble-mpi PRIVATE ${_hb_cli_libs} MPI::MPI_C)
    target_compile_options(hyperbubble-mpi PRIVATE ${HB_WARNINGS})
    set_target_properties(hyperbubble-mpi PROPERTIES LINKER_LANGUAGE CXX)
    _hb_sweep_setup(hyperbubble-mpi)
    install(TARGETS hyperbubble-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    message(STATUS "hyperbubble sweep: MPI ${MPI_C_VERSION}: building hyperbubble-mpi")
  endif()
endif()

# Paper figures 3-11 (figures/make.py, docs/figures.md): `cmake --build B --target figures`
# rewrites figures/*.png and figures/claims.json at the paper's resolution (fig. 4: 100 x 100,
# a few minutes on 2 cores); ctest runs a coarse version (tests/c/sweep.cmake).
if(TARGET hyperbubble)
  get_filename_component(_hb_sw_root ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
  if(HB_PLOT_PYTHON)
    add_custom_target(figures
      COMMAND ${HB_PLOT_PYTHON} ${_hb_sw_root}/figures/make.py --hb $<TARGET_FILE:hyperbubble>
              --out ${_hb_sw_root}/figures
      DEPENDS hyperbubble WORKING_DIRECTORY ${_hb_sw_root} USES_TERMINAL
      COMMENT "Regenerating figures/fig3..fig11.png (Gaudron et al. 2015) from hyperbubble")
  else()
    add_custom_target(figures
      COMMAND ${CMAKE_COMMAND} -E echo
              "figures need Python 3 with matplotlib: apt-get install python3-matplotlib, then reconfigure"
      COMMAND ${CMAKE_COMMAND} -E false)
  endif()
endif()
