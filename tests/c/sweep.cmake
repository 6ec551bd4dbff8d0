# Sweep tests: resume after SIGKILL and SIGINT (byte-identical CSV), thread-count
# independence, failed points, the small-amplitude resonance peak vs (3.5), plots, and a
# 2-rank MPI sweep identical to the serial one.  Driver: tests/sweep/sweep_test.sh.
if(TARGET hyperbubble)
  set(_hb_sw_test ${CMAKE_CURRENT_LIST_DIR}/../sweep/sweep_test.sh)
  foreach(_case kill sigint threads failed resonance)
    add_test(NAME sweep.${_case}
             COMMAND bash ${_hb_sw_test} ${_case} $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/sweep_${_case})
    set_tests_properties(sweep.${_case} PROPERTIES TIMEOUT 300 LABELS sweep)
  endforeach()
  add_test(NAME sweep.plot
           COMMAND bash ${_hb_sw_test} plot $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_plot "${HB_PLOT_PYTHON}")
  set_tests_properties(sweep.plot PROPERTIES TIMEOUT 300 LABELS "sweep;extended")
  # The sweep, series and events CSVs read with pandas.read_csv's defaults (skipped, exit 77,
  # without pandas: Debian's python3-pandas installs for /usr/bin/python3, not for the first
  # python3 on PATH, so look for it as python.cmake does for matplotlib), and checked against
  # the rules MATLAB's readtable needs (standard library only; Octave has no readtable).
  set(HB_PANDAS_PYTHON "" CACHE FILEPATH "Python 3 with pandas, for sweep.csv_pandas (optional)")
  if(NOT HB_PANDAS_PYTHON)
    foreach(_py IN ITEMS /usr/bin/python3 ${HB_PLOT_PYTHON} ${HB_PYTHON})
      execute_process(COMMAND ${_py} -c "import pandas" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(HB_PANDAS_PYTHON ${_py} CACHE FILEPATH "Python 3 with pandas" FORCE)
        break()
      endif()
    endforeach()
  endif()
  add_test(NAME sweep.csv_pandas
           COMMAND bash ${_hb_sw_test} csv_pandas $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_csv_pandas "${HB_PANDAS_PYTHON}")
  set_tests_properties(sweep.csv_pandas PROPERTIES TIMEOUT 300 LABELS sweep SKIP_RETURN_CODE 77)
  add_test(NAME sweep.csv_matlab
           COMMAND bash ${_hb_sw_test} csv_matlab $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_csv_matlab ${HB_PYTHON})
  set_tests_properties(sweep.csv_matlab PROPERTIES TIMEOUT 300 LABELS sweep)
  if(TARGET hyperbubble-mpi AND MPIEXEC_EXECUTABLE)
    add_test(NAME sweep.mpi
             COMMAND bash ${_hb_sw_test} mpi $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi ${MPIEXEC_EXECUTABLE}
                     $<TARGET_FILE:hyperbubble-mpi>)
    set_tests_properties(sweep.mpi PROPERTIES TIMEOUT 300 LABELS sweep)
    # kill -9 of a 2-rank mpirun mid-way (and of its orphaned ranks), resume under mpirun -np 2:
    # byte-identical to a serial uninterrupted run, journaled rows reused on both ranks
    add_test(NAME sweep.mpi_kill
             COMMAND bash ${_hb_sw_test} mpi_kill $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_kill ${MPIEXEC_EXECUTABLE}
                     $<TARGET_FILE:hyperbubble-mpi>)
    set_tests_properties(sweep.mpi_kill PROPERTIES TIMEOUT 600 LABELS "sweep;extended")
    # 2-rank journals resumed by 1 process or 3 ranks must be refused and leave nothing behind
    # (before the fix in cli_sweep.c a 1-process --resume ignored OUT.partial.RANK and
    # recomputed every point, and a refused -np 3 left OUT.partial.2 behind).
    add_test(NAME sweep.mpi_np
             COMMAND bash ${_hb_sw_test} mpi_np $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_np ${MPIEXEC_EXECUTABLE}
                     $<TARGET_FILE:hyperbubble-mpi>)
    set_tests_properties(sweep.mpi_np PROPERTIES TIMEOUT 600 LABELS "sweep;extended")
  endif()
endif()

# Figures 3-11 at coarse resolution (fig. 4 10 x 10, fig. 5 40 points) into the build tree, and
# the paper's two natural frequencies checked from the figure data.
if(TARGET hyperbubble AND HB_PLOT_PYTHON)
  add_test(NAME sweep.figures_coarse
           COMMAND bash ${_hb_sw_test} figures $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_figures "${HB_PLOT_PYTHON}")
  set_tests_properties(sweep.figures_coarse PROPERTIES TIMEOUT 600 LABELS "sweep;extended")
endif()

# The tests above that sweep build their kernels into the build tree's cache, as the ones
# sweep_kernel.cmake lists do (never into the user's ~/.cache).
foreach(_t sweep.csv_pandas sweep.csv_matlab sweep.mpi_kill sweep.mpi_np)
  if(TEST ${_t})
    set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT
                 HB_KERNEL_CACHE=${CMAKE_CURRENT_BINARY_DIR}/kernel_cache)
  endif()
endforeach()
