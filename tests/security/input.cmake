# tests/security/input.cmake: see security.cmake.  Scene files and the command line
# (tests/security/test_input.py, one ctest per class): nesting, NUL and newlines, file sizes,
# integer ranges, the smaller gaps, JSON strings, no shell, Ctrl-C while compiling, and the
# injection of C through a scene path (skipped, exit 77, until derive/ has its escaper).
if(TARGET hyperbubble)
  set(_hb_sec_input
    nesting:NestedScene:60 nul:NulAndNewline:60 file_caps:FileCaps:120 int_ranges:IntegerRanges:60
    gaps:SmallGaps:60 scene_json:ScenePathJson:120 no_shell:NoShell:180 interrupt:Interrupt:120
    codegen_injection:SceneInjectionCodegen:300)
  foreach(_t IN LISTS _hb_sec_input)
    string(REPLACE ":" ";" _f "${_t}")
    list(GET _f 0 _name)
    list(GET _f 1 _class)
    list(GET _f 2 _timeout)
    add_test(NAME security.input_${_name}
             COMMAND ${CMAKE_COMMAND} -E env HB_CLI=$<TARGET_FILE:hyperbubble>
                     PYTHONDONTWRITEBYTECODE=1
                     ${HB_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/test_input.py ${_class}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(security.input_${_name} PROPERTIES LABELS "security" TIMEOUT ${_timeout}
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()
