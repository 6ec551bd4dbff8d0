# Compiled sweep kernels: `hyperbubble sweep` compiles the scene once with the varied
# keys free and solves the points with it (src/cli/cli_sweep_kernel.c).  Driver:
# tests/sweep/kernel_test.sh.  Every sweep test builds its kernels into one cache in the build
# tree (HB_KERNEL_CACHE), never into the user's ~/.cache.
if(TARGET hyperbubble AND HB_PYTHON)
  set(_hb_kcache ${CMAKE_CURRENT_BINARY_DIR}/kernel_cache)
  add_test(NAME sweep.kernel
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../sweep/kernel_test.sh $<TARGET_FILE:hyperbubble>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_kernel)
  set_tests_properties(sweep.kernel PROPERTIES TIMEOUT 600 LABELS "sweep;extended")
  # a maximum-minimum pair of R inside one step, runtime and kernel (fails before 29f8abf: 34
  # maxima at rtol 1e-7, 36 at 1e-12, instead of 37)
  add_test(NAME events.ripple
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../sweep/ripple_test.sh $<TARGET_FILE:hyperbubble>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/events_ripple)
  set_tests_properties(events.ripple PROPERTIES TIMEOUT 600 LABELS "runtime;sweep")
  # the fig-4 scene's tolerances meet the map error 1e-5 at the map's worst points (fails with
  # rtol = atol = 1e-7: 2.3e-5)
  add_test(NAME sweep.fig4_tolerance
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../sweep/tolerance_test.sh
                   $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_fig4_tolerance)
  set_tests_properties(sweep.fig4_tolerance PROPERTIES TIMEOUT 300 LABELS sweep)
  # the lane path (--lanes) against the scalar path, -j 1 against -j 2, and its refusals
  add_test(NAME sweep.lanes
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/../sweep/lanes_test.sh $<TARGET_FILE:hyperbubble>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_lanes)
  set_tests_properties(sweep.lanes PROPERTIES TIMEOUT 120 LABELS sweep SKIP_RETURN_CODE 77)
  foreach(_t sweep.lanes sweep.kill sweep.sigint sweep.threads sweep.failed sweep.resonance sweep.plot
             sweep.mpi sweep.figures_coarse sweep.fig4_tolerance)
    if(TEST ${_t})
      set_property(TEST ${_t} APPEND PROPERTY ENVIRONMENT HB_KERNEL_CACHE=${_hb_kcache})
    endif()
  endforeach()
endif()
