# tests/security/output.cmake: see security.cmake.  What the tool writes: an output is never an
# input, never replaces a FIFO, symlink or device, a failed write is reported and leaves no
# partial file, --plot writes exactly the path given, --resume recomputes corrupt journal rows.
if(TARGET hyperbubble)
  foreach(_hb_case special same_file write_fail compiled plot journal)
    add_test(NAME security.output_${_hb_case}
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/output_test.sh ${_hb_case}
                     $<TARGET_FILE:hyperbubble> ${PROJECT_SOURCE_DIR})
    set_tests_properties(security.output_${_hb_case} PROPERTIES LABELS security TIMEOUT 120)
  endforeach()
endif()
