# Specialised solvers (issue 4; docs/design.md, "Specialised solvers").
#
#   hb_setup_compile_cli(TARGET)   adds `hyperbubble compile` to the CLI target (runtime.cmake)
#   hyperbubble_add_solver(NAME SCENE [FREE key1,key2] [METHOD m])
#                                  an executable NAME specialised for SCENE, in your build
#
# The generated C includes src/hb_compile_driver.h and hb_rk_inline.h, and links
# hyperbubble_lib; it is compiled with the project's warnings (-Werror).
set(_hb_solver_root ${CMAKE_CURRENT_LIST_DIR}/..)

function(hb_setup_compile_cli target)
  target_sources(${target} PRIVATE ${_hb_solver_root}/src/cli_compile.c)
  string(REPLACE ";" " " _warn "${HB_WARNINGS}")
  set(_inc "-I${_hb_solver_root}/src -I${_hb_solver_root}/src/rk -I${_hb_solver_root}/generated")
  if(DEFINED HB_DERIVED)
    string(APPEND _inc " -I${HB_DERIVED}/user")
  endif()
  target_compile_definitions(${target} PRIVATE HB_CLI_HAVE_COMPILE=1
    HB_PYTHON_EXE="${HB_PYTHON}" HB_DERIVE_PATH="${PROJECT_SOURCE_DIR}"
    HB_COMPILE_CC="${CMAKE_C_COMPILER}"
    HB_COMPILE_CFLAGS="-O3 -std=c11 ${_warn}"
    HB_COMPILE_INCLUDES="${_inc}"
    HB_COMPILE_LIBS="$<TARGET_FILE:hyperbubble_lib> $<TARGET_FILE:GSL::gsl> $<TARGET_FILE:GSL::gslcblas> $<TARGET_FILE:tomlplusplus::tomlplusplus> -lstdc++ -lm")
endfunction()

function(hyperbubble_add_solver name scene)
  cmake_parse_arguments(PARSE_ARGV 2 _a "" "FREE;METHOD" "")
  get_filename_component(_scene ${scene} ABSOLUTE)
  set(_c ${CMAKE_CURRENT_BINARY_DIR}/${name}.c)
  set(_args)
  if(_a_FREE)
    list(APPEND _args --free ${_a_FREE})
  endif()
  if(_a_METHOD)
    list(APPEND _args --method ${_a_METHOD})
  endif()
  add_custom_command(OUTPUT ${_c}
    COMMAND $<TARGET_FILE:hyperbubble> compile ${_scene} --emit-c ${_c} ${_args}
    DEPENDS ${_scene} hyperbubble ${_hb_solver_root}/derive/scene_rhs.py
            ${_hb_solver_root}/src/hb_compile.h ${_hb_solver_root}/src/hb_compile_driver.h
            ${_hb_solver_root}/src/hb_compile_loop.h
    COMMENT "hyperbubble compile: ${name} from ${scene}" VERBATIM)
  add_executable(${name} ${_c})
  target_include_directories(${name} PRIVATE ${_hb_solver_root}/src ${_hb_solver_root}/src/rk)
  target_link_libraries(${name} PRIVATE hyperbubble_lib)
  target_compile_options(${name} PRIVATE ${HB_WARNINGS})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()
