# Stepper tests (src/rk/): order conditions, convergence orders of the propagated, embedded and
# dense solutions, adaptive-mode failure handling, and inline == library bit for bit.
foreach(_t IN ITEMS test_rk test_rk_inline)
  add_executable(${_t} ${CMAKE_CURRENT_LIST_DIR}/${_t}.c)
  target_link_libraries(${_t} PRIVATE hb_rk)
  if(TARGET cmocka::cmocka)
    target_link_libraries(${_t} PRIVATE cmocka::cmocka)
  else()
    target_include_directories(${_t} PRIVATE ${CMOCKA_INCLUDE_DIR})
    target_link_libraries(${_t} PRIVATE ${CMOCKA_LIBRARIES})
  endif()
  target_compile_options(${_t} PRIVATE ${HB_WARNINGS})
  add_test(NAME rk.${_t} COMMAND ${_t})
  if(_t STREQUAL "test_rk_inline")
    # test_inline_no_heap counts heap calls through GNU ld's --wrap (the test defines __wrap_malloc)
    target_link_options(${_t} PRIVATE "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc")
  endif()
  set_tests_properties(rk.${_t} PROPERTIES TIMEOUT 120 LABELS rk)
endforeach()

# The committed generated/hb_rk_tableaux.h must be what derive/tableaux.py emits (it also
# re-verifies every order condition in exact rational arithmetic).  Standard library only.
if(HB_PYTHON)
  add_test(NAME rk.tableaux_fresh
           COMMAND ${HB_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/../../derive/tableaux.py --check)
  set_tests_properties(rk.tableaux_fresh PROPERTIES TIMEOUT 120 LABELS rk)
endif()
