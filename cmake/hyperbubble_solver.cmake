# Specialised solvers (docs/design.md, "Specialised solvers").
#
#   hb_setup_compile_cli(TARGET)   adds `hyperbubble compile` to the CLI target (runtime.cmake)
#   hyperbubble_add_solver(NAME SCENE [FREE key1,key2] [METHOD m])
#                                  an executable NAME specialised for SCENE, in your build:
#                                  this project's, or one with find_package(hyperbubble)
#                                  (installed with hyperbubbleConfig.cmake; project(... C CXX))
#
# The generated C includes src/specialise/hb_compile_driver.h and hb_rk_inline.h, and links
# hyperbubble_lib; it is compiled with the project's warnings (-Werror).
#
# Installed, `hyperbubble compile` (and the sweep's kernels) use the headers installed in
# HB_INSTALL_COMPILE_INCDIR (src/lib/lib.cmake) and the installed libhyperbubble.a, found
# relative to the executable; the build tree's while it exists (src/cli/cli_tools.h).
set(_hb_solver_root ${CMAKE_CURRENT_LIST_DIR}/..)

# The link flag of an imported library for an installed solver: -lNAME where the linker finds
# it anyway (a system directory), else its absolute path found at configure time.
function(_hb_link_flag out target)
  get_target_property(_loc ${target} LOCATION)
  get_filename_component(_dir "${_loc}" DIRECTORY)
  get_filename_component(_file "${_loc}" NAME)
  if(_dir IN_LIST CMAKE_C_IMPLICIT_LINK_DIRECTORIES AND _file MATCHES "^lib(.+)\\.(so|a)(\\..*)?$")
    set(${out} "-l${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${out} "${_loc}" PARENT_SCOPE)
  endif()
endfunction()

function(hb_setup_compile_cli target)
  target_sources(${target} PRIVATE ${_hb_solver_root}/src/cli/cli_compile.c
                                   ${_hb_solver_root}/src/cli/kernel_key.c
                                   ${_hb_solver_root}/src/cli/cli_spawn.c)
  string(REPLACE ";" " " _warn "${HB_WARNINGS}")
  if(HB_SANITIZE)
    # the generated solvers link the sanitised libhyperbubble: they need the runtime too
    string(APPEND _warn " -fsanitize=address,undefined -fno-omit-frame-pointer")
  endif()
  if(HB_COVERAGE)
    # likewise the instrumented libhyperbubble needs libgcov (undefined __gcov_merge_add otherwise)
    string(APPEND _warn " --coverage")
  endif()
  set(_inc "-I${_hb_solver_root}/src/specialise -I${_hb_solver_root}/src/lib")
  string(APPEND _inc " -I${_hb_solver_root}/src/rk -I${_hb_solver_root}/generated")
  if(DEFINED HB_DERIVED)
    string(APPEND _inc " -I${HB_DERIVED}/user")
  endif()
  # SUNDIALS CVODE (src/lib/lib.cmake, HB_CVODE_LIBS: absolute paths) where the library uses it
  set(_cvode_paths "")
  set(_cvode_flags "")
  foreach(_l ${HB_CVODE_LIBS})
    string(APPEND _cvode_paths "${_l} ")
    get_filename_component(_dir "${_l}" DIRECTORY)
    get_filename_component(_file "${_l}" NAME)
    if(_dir IN_LIST CMAKE_C_IMPLICIT_LINK_DIRECTORIES AND _file MATCHES "^lib(.+)\\.(so|a)(\\..*)?$")
      string(APPEND _cvode_flags "-l${CMAKE_MATCH_1} ")
    else()
      string(APPEND _cvode_flags "${_l} ")
    endif()
  endforeach()
  target_compile_definitions(${target} PRIVATE HB_CLI_HAVE_COMPILE=1
    HB_PYTHON_EXE="${HB_PYTHON}"
    HB_COMPILE_CC="${CMAKE_C_COMPILER}"
    HB_COMPILE_CFLAGS="-O3 -std=c11 ${_warn}"
    HB_COMPILE_INCLUDES="${_inc}"
    HB_COMPILE_MAIN="${_hb_solver_root}/src/specialise/solver_main.c"
    HB_COMPILE_LIBS="$<TARGET_FILE:hyperbubble_lib> $<TARGET_FILE:GSL::gsl> $<TARGET_FILE:GSL::gslcblas> $<TARGET_FILE:tomlplusplus::tomlplusplus> ${_cvode_paths}-lstdc++ -lm")

  # The installation: paths relative to the installed executable, and the libraries after it.
  file(RELATIVE_PATH _rel_inc ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_PREFIX}/${HB_INSTALL_COMPILE_INCDIR})
  file(RELATIVE_PATH _rel_lib ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_LIBDIR}/${CMAKE_STATIC_LIBRARY_PREFIX}hyperbubble${CMAKE_STATIC_LIBRARY_SUFFIX})
  set(_libs "")
  foreach(_t GSL::gsl GSL::gslcblas tomlplusplus::tomlplusplus)
    _hb_link_flag(_f ${_t})
    string(APPEND _libs "${_f} ")
  endforeach()
  target_compile_definitions(${target} PRIVATE HB_BUILD_TREE_LIB="$<TARGET_FILE:hyperbubble_lib>"
    HB_REL_COMPILE_INCDIR="${_rel_inc}" HB_REL_LIBRARY="${_rel_lib}"
    HB_INSTALL_LIBS="${_libs}${_cvode_flags}-lstdc++ -lm")

  # What the generated C includes (and solver_main.c, the program compiled beside it):
  # hb_specialised.h, hb_compile_driver.h and theirs (never
  # hb_internal.h: runtime internals are not installed), the steppers,
  # the models' E(L) headers (shipped and HB_MODEL_DIRS ones), in one directory.
  set(_hdrs "")
  foreach(_h hb_specialised.h hb_compile_driver.h hb_compile_loop.h hb_compile_lanes.h hb_compile_sincos.h
             hb_compiled.h hb_kernel.h solver_main.c)
    list(APPEND _hdrs ${_hb_solver_root}/src/specialise/${_h})
  endforeach()
  foreach(_h hb_loop_inline.h hb_events.h hyperbubble.h hb_model.h hb_model_support.h)
    list(APPEND _hdrs ${_hb_solver_root}/src/lib/${_h})
  endforeach()
  install(FILES ${_hdrs} DESTINATION ${HB_INSTALL_COMPILE_INCDIR})
  install(DIRECTORY ${_hb_solver_root}/src/rk/ DESTINATION ${HB_INSTALL_COMPILE_INCDIR}
          FILES_MATCHING PATTERN "*.h")
  file(GLOB _models CONFIGURE_DEPENDS ${_hb_solver_root}/generated/hb_model_*.h)
  install(FILES ${_models} ${_hb_solver_root}/generated/hb_rk_tableaux.h DESTINATION ${HB_INSTALL_COMPILE_INCDIR})
  if(DEFINED HB_DERIVED)
    install(DIRECTORY ${HB_DERIVED}/user/ DESTINATION ${HB_INSTALL_COMPILE_INCDIR}
            FILES_MATCHING PATTERN "hb_model_*.h")
  endif()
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
  if(TARGET hyperbubble) # this project's build
    set(_exe $<TARGET_FILE:hyperbubble>)
    set(_inc ${_hb_solver_root}/src/specialise ${_hb_solver_root}/src/lib ${_hb_solver_root}/src/rk
             ${_hb_solver_root}/generated)
    set(_deps hyperbubble ${_hb_solver_root}/derive/scene_rhs.py)
    set(_lib hyperbubble_lib)
    foreach(_h hb_specialised.h hb_compile_driver.h hb_compile_loop.h hb_compile_lanes.h hb_compile_sincos.h
               hb_compiled.h)
      set(_hdir_${_h} ${_hb_solver_root}/src/specialise)
    endforeach()
    set(_hdir_hb_loop_inline.h ${_hb_solver_root}/src/lib)
    set(_main ${_hb_solver_root}/src/specialise/solver_main.c)
    set(_hdir_hb_events.h ${_hb_solver_root}/src/lib)
  else() # find_package(hyperbubble): hyperbubbleConfig.cmake
    set(_exe ${HYPERBUBBLE_EXECUTABLE})
    set(_inc ${HYPERBUBBLE_COMPILE_INCLUDE_DIR})
    set(_deps ${HYPERBUBBLE_EXECUTABLE})
    set(_lib hyperbubble::hyperbubble)
    foreach(_h hb_specialised.h hb_compile_driver.h hb_compile_loop.h hb_compile_lanes.h hb_compile_sincos.h
               hb_compiled.h hb_loop_inline.h hb_events.h)
      set(_hdir_${_h} ${HYPERBUBBLE_COMPILE_INCLUDE_DIR}) # all in one directory once installed
    endforeach()
    set(_main ${HYPERBUBBLE_COMPILE_INCLUDE_DIR}/solver_main.c)
  endif()
  foreach(_h hb_specialised.h hb_compile_driver.h hb_compile_loop.h hb_compile_lanes.h hb_compile_sincos.h
             hb_compiled.h hb_loop_inline.h hb_events.h)
    list(APPEND _deps ${_hdir_${_h}}/${_h})
  endforeach()
  add_custom_command(OUTPUT ${_c}
    COMMAND ${_exe} compile ${_scene} --emit-c ${_c} ${_args}
    DEPENDS ${_scene} ${_deps}
    COMMENT "hyperbubble compile: ${name} from ${scene}" VERBATIM)
  add_executable(${name} ${_c} ${_main})
  target_include_directories(${name} PRIVATE ${_inc})
  target_link_libraries(${name} PRIVATE ${_lib})
  target_compile_options(${name} PRIVATE ${HB_WARNINGS})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
endfunction()
