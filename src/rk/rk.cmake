# Hand-written embedded Runge–Kutta steppers ("Steppers"; docs/design.md).
#   hb_rk         library: dopri5, tsit5, vern65, dop853 behind hb_rk.h (function-pointer RHS)
#   hb_rk_inline  header-only template hb_rk_inline.h for specialised solvers (fixed dimension,
#                 inlined RHS); the library is an instantiation of the same template.
# The tableaux come from derive/tableaux.py (exact coefficients, order conditions checked) as
# the committed, generated generated/hb_rk_tableaux.h; tests/c/rk.cmake checks that it is fresh.
set(_hb_rk_generated ${CMAKE_CURRENT_LIST_DIR}/../../generated)
add_library(hb_rk_inline INTERFACE)
target_include_directories(hb_rk_inline INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}>
                                                  $<BUILD_INTERFACE:${_hb_rk_generated}>)

add_library(hb_rk STATIC ${CMAKE_CURRENT_LIST_DIR}/hb_rk.c)
target_include_directories(hb_rk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}>
                                        $<BUILD_INTERFACE:${_hb_rk_generated}>)
target_compile_options(hb_rk PRIVATE ${HB_WARNINGS})
set_target_properties(hb_rk PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(UNIX)
  target_link_libraries(hb_rk PUBLIC m)
  target_link_libraries(hb_rk_inline INTERFACE m)
endif()

# Headers for embedding projects and generated specialised solvers (hyperbubble compile):
# the template needs all four.
install(FILES ${CMAKE_CURRENT_LIST_DIR}/hb_rk.h ${CMAKE_CURRENT_LIST_DIR}/hb_rk_inline.h
              ${CMAKE_CURRENT_LIST_DIR}/hb_rk_method.h ${_hb_rk_generated}/hb_rk_tableaux.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hyperbubble)
